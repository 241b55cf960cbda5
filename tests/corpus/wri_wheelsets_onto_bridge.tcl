# Six wheelsets (twelve WRI elements) rolling from the approach onto a 20 m simply supported
# girder at 25 m/s, written as an OpenSees user writes it: UIC60 rails of elastic beams on
# twoNodeLink rail pads over the girder and on fixed approach nodes (so the two rails of an
# approach are joined only through the girder), each axle a stiff beam between its wheel nodes,
# S1002/UIC60, a static stage holding x and yaw by sp, Transformation and UmfPack, Rayleigh
# (beta K committed). In wrisees the twelve elements make a capacitance matrix of order 108,
# split at a cross-section between the wheelsets (docs/fe-core.md §5f). Ordered by the graph's
# levels (until 2026-12-25) the elements on this approach sat left wheels at one end, right
# wheels at the other, and the split needed 58 separator equations instead of 12-18; the
# -fullFactor run and OpenSees check the answers either way.
set out [lindex $argv 0]; file mkdir $out
wipe
model BasicBuilder -ndm 3 -ndf 6
set dx 0.5; set nRail 74; set x0 -12.0
geomTransf Linear 1 0 0 1
uniaxialMaterial Elastic 1 1.0e8
uniaxialMaterial Elastic 2 1.0e9
uniaxialMaterial Elastic 3 1.0e5
foreach side {1 -1} base {1000 2000} {
  set rail {}
  for {set i 0} {$i <= $nRail} {incr i} {
    set x [expr {$x0 + $dx * $i}]
    node [expr {$base + $i}] $x [expr {$side * 0.7525}] 0.0
    lappend rail [expr {$base + $i}]
  }
  for {set i 0} {$i < $nRail} {incr i} {
    element elasticBeamColumn [expr {$base + $i}] [expr {$base + $i}] [expr {$base + $i + 1}] 7.69e-3 2.06e11 7.9e10 2.1e-6 3.06e-5 5.1e-6 1 -mass 60.3
  }
  set rails($side) $rail
}
# girder nodes every 0.5 m from x = 0 to 20 under the rails
for {set i 0} {$i <= 40} {incr i} { node [expr {3000 + $i}] [expr {$dx * $i}] 0.0 -0.4 }
# Bearings as stiff zeroLength springs to fixed nodes: OpenSees 3.8's Transformation handler
# gives another answer when a rigidLink's retained node carries fix (docs/compatibility.md).
node 3900 0.0 0.0 -0.4; node 3940 20.0 0.0 -0.4; fix 3900 1 1 1 1 1 1; fix 3940 1 1 1 1 1 1
uniaxialMaterial Elastic 9 1.0e12
uniaxialMaterial Elastic 8 1.0
element zeroLength 3900 3900 3000 -mat 9 9 9 9 8 8 -dir 1 2 3 4 5 6
element zeroLength 3940 3940 3040 -mat 8 9 9 9 8 8 -dir 1 2 3 4 5 6
for {set i 0} {$i < 40} {incr i} {
  element elasticBeamColumn [expr {3000 + $i}] [expr {3000 + $i}] [expr {3001 + $i}] 2.5 3.45e10 1.44e10 1.2 1.1 4.0 1 -mass 6000.0
}
# rail pads: over the girder to its nodes (rigid arms by rigidLink), elsewhere to fixed ground
set pad 0
foreach side {1 -1} base {1000 2000} {
  for {set i 0} {$i <= $nRail} {incr i} {
    set x [expr {$x0 + $dx * $i}]
    set g [expr {int(round($x / $dx))}]
    node [expr {5000 + [incr pad]}] $x [expr {$side * 0.7525}] -0.2
    if {$g >= 0 && $g <= 40} {
      rigidLink beam [expr {3000 + $g}] [expr {5000 + $pad}]
    } else {
      fix [expr {5000 + $pad}] 1 1 1 1 1 1
    }
    element twoNodeLink [expr {6000 + $pad}] [expr {5000 + $pad}] [expr {$base + $i}] -mat 2 2 1 3 3 3 -dir 1 2 3 4 5 6 -orient 0 0 1 1 0 0
  }
}
set z 0.43
set centres {}; set wri {}
for {set k 0} {$k < 6} {incr k} {
  set c [expr {100 + 10 * $k}]; set x [expr {-11.5 + 2.5 * $k}]
  node $c $x 0.0 $z -mass 933 933 933 461.4 61.6 461.4
  node [expr {$c + 1}] $x 0.7523 $z; node [expr {$c + 2}] $x -0.7523 $z
  element elasticBeamColumn $c $c [expr {$c + 1}] 1.0e-2 2.06e11 7.9e10 1.0e-4 5.0e-5 5.0e-5 1
  element elasticBeamColumn [expr {$c + 1000}] $c [expr {$c + 2}] 1.0e-2 2.06e11 7.9e10 1.0e-4 5.0e-5 5.0e-5 1
  element WRI [expr {$c + 10000}] [expr {$c + 1}] -rail {*}$rails(1) -v 25 -side left -r0 0.43
  element WRI [expr {$c + 10001}] [expr {$c + 2}] -rail {*}$rails(-1) -v 25 -side right -r0 0.43
  fix $c 0 0 0 0 1 0
  lappend centres $c; lappend wri [expr {$c + 10000}] [expr {$c + 10001}]
}
timeSeries Linear 1
pattern Plain 1 1 { foreach c $centres { load $c 0 0 -1.0e5 0 0 0 } }
pattern Plain 2 1 { foreach c $centres { sp $c 1 0.0; sp $c 6 0.0 } }
constraints Transformation; numberer RCM; system UmfPack
test NormUnbalance 1e-4 30; algorithm Newton; integrator LoadControl 0.25
analysis Static
if {[analyze 4] != 0} { error "static stage failed" }
loadConst -time 0.0
remove loadPattern 2
wipeAnalysis
rayleigh 0.0 0.0 0.0 1.0e-4
recorder Node -file $out/girder.out -time -precision 12 -node 3020 3010 -dof 3 disp
recorder Node -file $out/wheelsets.out -time -precision 12 -node {*}$centres -dof 2 3 disp
recorder Element -file $out/contact.out -time -precision 12 -ele {*}$wri globalForce
constraints Transformation; numberer RCM; system UmfPack
test NormUnbalance 1e-4 30; algorithm Newton; integrator Newmark 0.5 0.25
analysis Transient
if {[analyze 300 0.001] != 0} { error "transient failed" }
