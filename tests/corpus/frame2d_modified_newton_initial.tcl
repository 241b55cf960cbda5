# A 2D three-storey P-Delta frame pushed laterally in twenty steps with ModifiedNewton
# -initial and NormUnbalance, then the same push with Newton and EnergyIncr; Plain
# constraints, BandGeneral.
set out [lindex $argv 0]; file mkdir $out
foreach name {modified_initial newton_energy} alg {{ModifiedNewton -initial} Newton} t {{NormUnbalance 1e-4 200} {EnergyIncr 1e-10 30}} {
  wipe
  model basic -ndm 2 -ndf 3
  foreach j {0 1 2 3} {
    foreach i {0 1} { node [expr {10 * $j + $i + 1}] [expr {7.0 * $i}] [expr {3.5 * $j}] }
  }
  fix 1 1 1 1; fix 2 1 1 1
  geomTransf PDelta 1; geomTransf Linear 2
  set e 0
  foreach j {0 1 2} { foreach i {1 2} {
    element elasticBeamColumn [incr e] [expr {10 * $j + $i}] [expr {10 * ($j + 1) + $i}] 0.16 3.0e10 2.1e-3 1
  } }
  foreach j {1 2 3} { element elasticBeamColumn [incr e] [expr {10 * $j + 1}] [expr {10 * $j + 2}] 0.2 3.0e10 4.0e-3 2 }
  pattern Plain 1 Linear { foreach j {1 2 3} { load [expr {10 * $j + 1}] 0 -6.0e5 0; load [expr {10 * $j + 2}] 0 -6.0e5 0 } }
  constraints Plain; numberer RCM; system BandGeneral
  test NormDispIncr 1e-12 20; algorithm Newton; integrator LoadControl 0.5
  analysis Static
  if {[analyze 2] != 0} { error "gravity failed" }
  loadConst -time 0.0
  pattern Plain 2 Linear { load 31 6.0e4 0 0; load 21 4.0e4 0 0; load 11 2.0e4 0 0 }
  recorder Node -file $out/$name.out -time -precision 12 -node 11 21 31 -dof 1 disp
  test {*}$t; algorithm {*}$alg; integrator LoadControl 0.05
  if {[analyze 20] != 0} { error "$alg push failed" }
}
