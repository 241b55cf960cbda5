# A rigid-ish deck block on four zeroLength bearings (oriented, elastic in six directions),
# mass on the deck node, a horizontal ground-acceleration-like force history (Path from a file
# of times and a file of values), Newmark, Newton, SparseGeneral.
set out [lindex $argv 0]; file mkdir $out
wipe
model BasicBuilder -ndm 3 -ndf 6
node 1 0.0 0.0 1.0 -mass 2.0e5 2.0e5 2.0e5 1.0e6 1.0e6 2.0e6
set k 1
foreach x {-3.0 3.0} { foreach y {-2.0 2.0} {
  node [expr {10 + $k}] $x $y 0.0; fix [expr {10 + $k}] 1 1 1 1 1 1
  node [expr {20 + $k}] $x $y 0.0
  rigidLink beam 1 [expr {20 + $k}]
  incr k
} }
uniaxialMaterial Elastic 1 2.0e7
uniaxialMaterial Elastic 2 3.0e9
uniaxialMaterial Elastic 3 1.0e6
for {set k 1} {$k <= 4} {incr k} {
  element zeroLength $k [expr {10 + $k}] [expr {20 + $k}] -mat 1 1 2 3 3 3 -dir 1 2 3 4 5 6 -orient 1 1 0 -1 1 0
}
set tf [open $out/ft.txt w]; set vf [open $out/fv.txt w]
for {set i 0} {$i <= 40} {incr i} { puts $tf [expr {$i * 0.025}]; puts $vf [expr {sin(0.7 * $i) * exp(-0.05 * $i)}] }
close $tf; close $vf
timeSeries Path 2 -fileTime $out/ft.txt -filePath $out/fv.txt -factor 2.0e5
pattern Plain 1 2 { load 1 1.0 0.5 0.0 0.0 0.0 0.3 }
recorder Node -file $out/deck.out -time -precision 12 -node 1 -dof 1 2 6 disp
recorder Element -file $out/bearing.out -time -precision 12 -ele 1 3 force
constraints Transformation; numberer RCM; system SparseGeneral
test NormDispIncr 1e-12 10; algorithm Newton; integrator Newmark 0.5 0.25
analysis Transient
if {[analyze 150 0.01] != 0} { error "failed" }
