# A two-storey 3D building frame with rigidDiaphragm floors (perpDirn 3, a master node at each
# floor's centre of mass carrying the floor mass), eigen, Rayleigh from two modes, then an
# eccentric lateral force history (Path) with Newmark; Transformation, UmfPack. And a 2D
# portal with rigidDiaphragm 3 tying a floor (in-plane rigid motion).
set out [lindex $argv 0]; file mkdir $out
wipe
model BasicBuilder -ndm 3 -ndf 6
set H 3.6
set cols {}
foreach x {0.0 6.0 12.0} { foreach y {0.0 5.0} {
  lappend cols [list $x $y]
} }
set k 0
foreach c $cols {
  incr k
  lassign $c x y
  node $k $x $y 0.0; fix $k 1 1 1 1 1 1
  node [expr {100 + $k}] $x $y $H
  node [expr {200 + $k}] $x $y [expr {2 * $H}]
}
node 1000 6.3 2.4 $H -mass 6.0e4 6.0e4 0.0 0.0 0.0 1.2e6
node 2000 6.3 2.4 [expr {2 * $H}] -mass 4.5e4 4.5e4 0.0 0.0 0.0 9.0e5
fix 1000 0 0 1 1 1 0; fix 2000 0 0 1 1 1 0
rigidDiaphragm 3 1000 101 102 103 104 105 106
rigidDiaphragm 3 2000 201 202 203 204 205 206
geomTransf Linear 1 1 0 0
geomTransf Linear 2 0 0 1
for {set c 1} {$c <= 6} {incr c} {
  element elasticBeamColumn $c $c [expr {100 + $c}] 0.16 3.0e10 1.25e10 3.6e-3 2.1e-3 2.1e-3 1
  element elasticBeamColumn [expr {10 + $c}] [expr {100 + $c}] [expr {200 + $c}] 0.16 3.0e10 1.25e10 3.6e-3 2.1e-3 2.1e-3 1
}
set e 100
foreach lvl {100 200} {
  foreach {a b} {1 3 3 5 2 4 4 6 1 2 3 4 5 6} {
    element elasticBeamColumn [incr e] [expr {$lvl + $a}] [expr {$lvl + $b}] 0.18 3.0e10 1.25e10 2.5e-3 5.4e-3 1.5e-3 2
  }
}
constraints Transformation
set lam [eigen 2]
set f [open $out/eigen.out w]; puts $f $lam; close $f
set w1 [expr {sqrt([lindex $lam 0])}]; set w2 [expr {sqrt([lindex $lam 1])}]
rayleigh [expr {0.05 * 2 * $w1 * $w2 / ($w1 + $w2)}] 0.0 0.0 [expr {0.05 * 2 / ($w1 + $w2)}]
timeSeries Path 1 -time {0.0 0.1 0.25 0.4 0.6 3.0} -values {0.0 1.0 -0.8 0.5 0.0 0.0} -factor 1.0e5
pattern Plain 1 1 { load 2000 1.0 0.4 0.0 0.0 0.0 0.6; load 1000 0.5 0.2 0.0 0.0 0.0 0.3 }
recorder Node -file $out/floors.out -time -precision 12 -node 1000 2000 -dof 1 2 6 disp
recorder Node -file $out/corners.out -time -precision 12 -node 101 206 -dof 1 2 disp
recorder Element -file $out/columns.out -time -precision 12 -ele 1 16 localForce
numberer RCM; system UmfPack
test NormDispIncr 1e-12 10; algorithm Newton; integrator Newmark 0.5 0.25
analysis Transient
if {[analyze 300 0.005] != 0} { error "3D frame failed" }

wipe
model basic -ndm 2 -ndf 3
node 1 0.0 0.0; node 2 5.0 0.0; node 3 10.0 0.0
fix 1 1 1 1; fix 2 1 1 1; fix 3 1 1 1
node 11 0.0 3.0; node 12 5.0 3.0; node 13 10.0 3.0
node 20 5.0 3.0 -mass 3.0e4 3.0e4 1.0e5
rigidDiaphragm 3 20 11 12 13
geomTransf Linear 1
foreach i {1 2 3} { element elasticBeamColumn $i $i [expr {10 + $i}] 0.09 3.0e10 6.75e-4 1 }
pattern Plain 1 Linear { load 20 5.0e4 -1.0e5 2.0e4 }
constraints Transformation; numberer RCM; system BandGeneral
test NormDispIncr 1e-12 10; algorithm Linear; integrator LoadControl 1.0
analysis Static
analyze 1
set f [open $out/portal2d.out w]
foreach n {11 12 13 20} { puts $f [nodeDisp $n] }
close $f
