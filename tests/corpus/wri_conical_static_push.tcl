# A conical wheelset (1:20 cones on circular rail crowns) placed 20 um low, the usual way
# to start a static stage in contact, pushed 1 mm sideways by sp in the static stage (x and
# yaw held), then released at 20 m/s: the kinematic (Klingel) oscillation. Transformation,
# numberer RCM, UmfPack.
set out [lindex $argv 0]; file mkdir $out
wipe
model BasicBuilder -ndm 3 -ndf 6
foreach side {1 -1} base {1000 2000} {
  set rail {}
  for {set i 0} {$i <= 60} {incr i} {
    node [expr {$base + $i}] [expr {1.0 * $i}] [expr {$side * 0.75}] 0.0
    fix [expr {$base + $i}] 1 1 1 1 1 1
    lappend rail [expr {$base + $i}]
  }
  set rails($side) $rail
}
set z [expr {0.45 - 2.0e-5}]
node 100 2.0 0.0 $z -mass 1200 1200 1200 500 80 500
node 101 2.0 0.75 $z
node 102 2.0 -0.75 $z
geomTransf Linear 1 0 0 1
element elasticBeamColumn 1 100 101 0.0314 2.06e11 7.9e10 1.57e-4 7.85e-5 7.85e-5 1
element elasticBeamColumn 2 100 102 0.0314 2.06e11 7.9e10 1.57e-4 7.85e-5 7.85e-5 1
element WRI 11 101 -rail {*}$rails(1) -v 20 -side left -wheel conical 0.05 -railProfile circle 0.3 -cant 0 -r0 0.45 -creep kalker
element WRI 12 102 -rail {*}$rails(-1) -v 20 -side right -wheel conical 0.05 -railProfile circle 0.3 -cant 0 -r0 0.45 -creep kalker
fix 100 0 0 0 0 1 0
timeSeries Linear 1
pattern Plain 1 1 { load 100 0 0 -1.0e5 0 0 0 }
pattern Plain 2 1 { sp 100 1 0.0; sp 100 2 1.0e-3; sp 100 6 0.0 }
recorder Node -file $out/axle.out -time -precision 12 -node 100 -dof 1 2 3 4 6 disp
recorder Element -file $out/contact.out -time -precision 12 -ele 11 12 globalForce
constraints Transformation; numberer RCM; system UmfPack
test NormUnbalance 1e-6 30; algorithm Newton; integrator LoadControl 0.25
analysis Static
if {[analyze 4] != 0} { error "static stage failed" }
loadConst -time 0.0
remove loadPattern 2
wipeAnalysis
constraints Transformation; numberer RCM; system UmfPack
test NormUnbalance 1e-6 30; algorithm Newton; integrator Newmark 0.5 0.25
analysis Transient
if {[analyze 1500 0.001] != 0} { error "transient failed" }
