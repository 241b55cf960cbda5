# A 3D frame with nodal masses only (node -mass and the mass command), eigen of three modes,
# eigenvectors of two nodes, then Rayleigh and a free vibration from an initial push pattern
# removed after the first stage.
set out [lindex $argv 0]; file mkdir $out
wipe
model BasicBuilder -ndm 3 -ndf 6
set k 1
foreach x {0.0 7.0} { foreach y {0.0 6.0} {
  node $k $x $y 0.0; fix $k 1 1 1 1 1 1
  node [expr {10 + $k}] $x $y 4.0 -mass 8000.0 8000.0 8000.0 0.0 0.0 0.0
  incr k
} }
node 20 3.5 3.0 4.0
mass 20 30000.0 30000.0 30000.0 1.0e4 1.0e4 2.0e5
foreach n {11 12 13 14} { rigidLink beam 20 $n }
geomTransf Linear 1 1 0 0
for {set c 1} {$c <= 4} {incr c} { element elasticBeamColumn $c $c [expr {10 + $c}] 0.25 3.0e10 1.25e10 8.0e-3 5.2e-3 5.2e-3 1 }
constraints Transformation
set lam [eigen 3]
set f [open $out/eigen.out w]
puts $f $lam
# A mode's sign is arbitrary: each is written with its largest component at node 20 positive.
foreach m {1 2 3} {
  set ref [nodeEigenvector 20 $m]; set big 0.0
  foreach c $ref { if {abs($c) > abs($big)} { set big $c } }
  set sgn [expr {$big < 0 ? -1.0 : 1.0}]
  foreach n {20 11} {
    set row {}
    foreach c [nodeEigenvector $n $m] { lappend row [expr {$sgn * $c}] }
    puts $f $row
  }
}
close $f
set w1 [expr {sqrt([lindex $lam 0])}]; set w3 [expr {sqrt([lindex $lam 2])}]
rayleigh [expr {0.04 * $w1 * $w3 / ($w1 + $w3)}] 0.0 0.0 [expr {0.04 / ($w1 + $w3)}]
pattern Plain 1 Linear { load 20 2.0e4 1.0e4 0 0 0 5.0e4 }
numberer RCM; system BandGeneral
test NormDispIncr 1e-12 10; algorithm Newton; integrator LoadControl 1.0
analysis Static
analyze 1
set f [open $out/pushed.out w]; puts $f [nodeDisp 20]; close $f
loadConst -time 0.0
remove loadPattern 1
wipeAnalysis
recorder Node -file $out/free.out -time -precision 12 -node 20 -dof 1 2 6 disp
constraints Transformation; numberer RCM; system UmfPack
test NormDispIncr 1e-12 10; algorithm Newton; integrator Newmark 0.5 0.25
analysis Transient
if {[analyze 250 0.01] != 0} { error "failed" }
