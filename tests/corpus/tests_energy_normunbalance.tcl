# The convergence tests EnergyIncr, NormUnbalance and NormDispIncr on one P-Delta cantilever
# under a growing axial and lateral load, with the iteration counts written out.
set out [lindex $argv 0]; file mkdir $out
foreach t {{EnergyIncr 1e-9 30} {NormUnbalance 1e-6 30} {NormDispIncr 1e-12 30}} {
  wipe
  model basic -ndm 2 -ndf 3
  for {set i 0} {$i <= 8} {incr i} { node [expr {$i + 1}] 0.0 [expr {0.5 * $i}] }
  fix 1 1 1 1
  geomTransf PDelta 1
  for {set i 1} {$i <= 8} {incr i} { element elasticBeamColumn $i $i [expr {$i + 1}] 0.01 2.0e11 2.0e-5 1 }
  pattern Plain 1 Linear { load 9 2.0e3 -4.0e5 0.0 }
  constraints Plain; numberer RCM; system BandGeneral
  test {*}$t; algorithm Newton; integrator LoadControl 0.2
  analysis Static
  set f [open $out/[lindex $t 0].out w]
  for {set s 1} {$s <= 5} {incr s} {
    if {[analyze 1] != 0} { error "$t failed" }
    puts $f "[nodeDisp 9 1] [nodeDisp 9 2] [testIter]"
  }
  close $f
}
