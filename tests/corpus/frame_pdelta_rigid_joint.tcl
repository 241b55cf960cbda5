# A rigid-frame bridge: P-Delta piers joined monolithically to the girder by rigidLink beam
# (the pier top is the constrained node, 1.5 m below the girder axis), Transformation,
# gravity in 10 load steps, then a lateral gust by a Path series (Newmark, UmfPack).
set out [lindex $argv 0]; file mkdir $out
wipe
model BasicBuilder -ndm 3 -ndf 6
for {set i 0} {$i <= 12} {incr i} { node [expr {$i + 1}] [expr {$i * 5.0}] 0.0 12.0 }
fix 1 0 1 1 1 0 0; fix 13 0 1 1 1 0 0
foreach k {1 2} x {20.0 40.0} g {5 9} {
  node [expr {100 + $k}] $x 0.0 0.0; fix [expr {100 + $k}] 1 1 1 1 1 1
  node [expr {110 + $k}] $x 0.0 10.5
  rigidLink beam $g [expr {110 + $k}]
}
geomTransf Linear 1 0 0 1
geomTransf PDelta 2 0 1 0
for {set i 1} {$i <= 12} {incr i} { element elasticBeamColumn $i $i [expr {$i + 1}] 6.5 3.3e10 1.4e10 7.0 3.5 30.0 1 -mass 16250.0 }
element elasticBeamColumn 101 101 111 4.0 3.3e10 1.4e10 4.5 1.3 1.3 2 -mass 10000.0
element elasticBeamColumn 102 102 112 4.0 3.3e10 1.4e10 4.5 1.3 1.3 2 -mass 10000.0
timeSeries Linear 1
pattern Plain 1 1 { for {set i 1} {$i <= 13} {incr i} { load $i 0 0 [expr {-16250.0 * 9.81 * 5.0}] 0 0 0 } }
constraints Transformation; numberer RCM; system BandGeneral
test NormDispIncr 1.0e-10 20; algorithm Newton; integrator LoadControl 0.1
analysis Static
if {[analyze 10] != 0} { error "gravity failed" }
set f [open $out/static.out w]
foreach n {5 7 9 111 112} { puts $f [nodeDisp $n] }
puts $f [eleResponse 101 force]; puts $f [eleResponse 102 localForce]
close $f
loadConst -time 0.0
wipeAnalysis
timeSeries Path 2 -time {0.0 0.2 0.4 0.6 3.0} -values {0.0 1.0 0.3 0.0 0.0}
pattern Plain 2 2 { foreach n {3 5 7 9 11} { load $n 0 1.5e5 0 0 0 0 } }
recorder Node -file $out/lateral.out -time -precision 12 -node 5 7 9 -dof 2 4 disp
recorder Node -file $out/pier_top.out -time -precision 12 -node 111 112 -dof 1 2 3 disp
recorder Element -file $out/pier_force.out -time -precision 12 -ele 101 102 localForce
constraints Transformation; numberer RCM; system UmfPack
test NormDispIncr 1.0e-10 20; algorithm Newton; integrator Newmark 0.5 0.25
analysis Transient
if {[analyze 200 0.01] != 0} { error "transient failed" }
