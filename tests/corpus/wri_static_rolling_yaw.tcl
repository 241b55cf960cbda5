# A wheelset whose yaw in the static stage is held only by its contact: -staticCreep rolling
# gives the steady-rolling creep forces that restrain yaw and lateral motion (only x, which
# creep does not see, is fixed); a yaw moment and a lateral force in load steps, the
# steady-state angle of attack and creep forces recorded.
set out [lindex $argv 0]; file mkdir $out
wipe
model BasicBuilder -ndm 3 -ndf 6
foreach side {1 -1} base {1000 2000} {
  set rail {}
  for {set i 0} {$i <= 6} {incr i} {
    node [expr {$base + $i}] [expr {1.0 * $i}] [expr {$side * 0.7525}] 0.0
    fix [expr {$base + $i}] 1 1 1 1 1 1
    lappend rail [expr {$base + $i}]
  }
  set rails($side) $rail
}
set z [expr {0.43 - 2.0e-5}]
node 100 3.0 0.0 $z; node 101 3.0 0.7523 $z; node 102 3.0 -0.7523 $z
geomTransf Linear 1 0 0 1
element elasticBeamColumn 1 100 101 1.0e-2 2.06e11 7.9e10 1.0e-4 5.0e-5 5.0e-5 1
element elasticBeamColumn 2 100 102 1.0e-2 2.06e11 7.9e10 1.0e-4 5.0e-5 5.0e-5 1
foreach tag {11 12} wheel {101 102} side {left right} s {1 -1} {
  element WRI $tag $wheel -rail {*}$rails($s) -v 30 -side $side -r0 0.43 -staticCreep rolling
}
fix 100 1 0 0 0 1 0
timeSeries Linear 1
pattern Plain 1 1 { load 100 0 0 -1.2e5 0 0 0 }
pattern Plain 2 1 { load 100 0 2.0e3 0 0 0 1.5e3 }
recorder Node -file $out/axle.out -time -precision 12 -node 100 -dof 1 2 3 4 6 disp
recorder Element -file $out/creep.out -time -precision 12 -ele 11 12 contactForce
constraints Transformation; numberer RCM; system UmfPack
test NormUnbalance 1e-6 40; algorithm Newton; integrator LoadControl 0.1
analysis Static
if {[analyze 10] != 0} { error "static rolling stage failed" }
