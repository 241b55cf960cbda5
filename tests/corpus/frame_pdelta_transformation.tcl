# A 3D pier-girder frame as OpenSees users build it: P-Delta piers, an elastic girder,
# rigidLink beam joints (Transformation), twoNodeLink bearings, a gravity stage with
# BandGeneral, loadConst, eigen, Rayleigh from two modes, then a moving load built from one
# Path series per girder node (UmfPack, Newmark, Newton). Output: recorders in argv 0.
set out [lindex $argv 0]
file mkdir $out
wipe
model BasicBuilder -ndm 3 -ndf 6

set L 24.0; set nSpan 3; set nPerSpan 6; set H 9.0
set dx [expr {$L / $nPerSpan}]
set nG [expr {$nSpan * $nPerSpan}]
# girder nodes 1..nG+1 at z = H + 1.2
for {set i 0} {$i <= $nG} {incr i} { node [expr {$i + 1}] [expr {$i * $dx}] 0.0 [expr {$H + 1.2}] }
# piers at the inner supports: base 100+k, top 110+k, bearing top 120+k
for {set k 1} {$k < $nSpan} {incr k} {
  set x [expr {$k * $L}]
  node [expr {100 + $k}] $x 0.0 0.0
  node [expr {110 + $k}] $x 0.0 $H
  node [expr {120 + $k}] $x 0.0 [expr {$H + 0.4}]
  fix [expr {100 + $k}] 1 1 1 1 1 1
}
# abutments: fixed bearing bottoms 200, 201; bearing tops 210, 211 under the girder ends
node 200 0.0 0.0 [expr {$H + 0.2}];  node 210 0.0 0.0 [expr {$H + 0.6}]
node 201 [expr {$nSpan * $L}] 0.0 [expr {$H + 0.2}]; node 211 [expr {$nSpan * $L}] 0.0 [expr {$H + 0.6}]
fix 200 1 1 1 1 1 1; fix 201 1 1 1 1 1 1

geomTransf Linear 1 0 0 1
geomTransf PDelta 2 1 0 0
set E 3.45e10; set G [expr {$E / 2.4}]
for {set i 1} {$i <= $nG} {incr i} {
  element elasticBeamColumn $i $i [expr {$i + 1}] 7.2 $E $G 9.5 4.1 38.0 1 -mass 18000.0
}
for {set k 1} {$k < $nSpan} {incr k} {
  element elasticBeamColumn [expr {100 + $k}] [expr {100 + $k}] [expr {110 + $k}] 6.0 $E $G 8.0 4.5 4.5 2 -mass 15000.0
}
# bearings: elastomeric, stiff vertically
uniaxialMaterial Elastic 1 2.0e9
uniaxialMaterial Elastic 2 1.5e7
uniaxialMaterial Elastic 3 1.0e8
for {set k 1} {$k < $nSpan} {incr k} {
  element twoNodeLink [expr {300 + $k}] [expr {110 + $k}] [expr {120 + $k}] -mat 1 2 2 3 3 3 -dir 1 2 3 4 5 6 -orient 0 0 1 1 0 0
  rigidLink beam [expr {$k * $nPerSpan + 1}] [expr {120 + $k}]
}
element twoNodeLink 310 200 210 -mat 1 2 2 3 3 3 -dir 1 2 3 4 5 6 -orient 0 0 1 1 0 0
element twoNodeLink 311 201 211 -mat 1 2 2 3 3 3 -dir 1 2 3 4 5 6 -orient 0 0 1 1 0 0
rigidLink beam 1 210
rigidLink beam [expr {$nG + 1}] 211

# gravity: the girder's and piers' weight as nodal loads, and a superimposed dead load
timeSeries Linear 1
pattern Plain 1 1 {
  for {set i 1} {$i <= $nG + 1} {incr i} {
    set w [expr {($i == 1 || $i == $nG + 1) ? 0.5 : 1.0}]
    load $i 0.0 0.0 [expr {-$w * (18000.0 + 6000.0) * 9.81 * $dx}] 0.0 0.0 0.0
  }
  for {set k 1} {$k < $nSpan} {incr k} { load [expr {110 + $k}] 0.0 0.0 [expr {-15000.0 * 9.81 * $H}] 0.0 0.0 0.0 }
}
constraints Transformation
numberer RCM
system BandGeneral
test NormDispIncr 1.0e-10 20
algorithm Newton
integrator LoadControl 0.1
analysis Static
if {[analyze 10] != 0} { error "gravity stage failed" }
loadConst -time 0.0

set f [open $out/gravity.out w]
foreach n {4 7 10 13 16 111 112} { puts $f [nodeDisp $n] }
puts $f [eleResponse 101 force]
close $f

set lam [eigen 4]
set f [open $out/eigen.out w]; puts $f $lam; close $f
set w1 [expr {sqrt([lindex $lam 0])}]; set w3 [expr {sqrt([lindex $lam 2])}]
set xi 0.02
set a0 [expr {$xi * 2.0 * $w1 * $w3 / ($w1 + $w3)}]
set a1 [expr {$xi * 2.0 / ($w1 + $w3)}]
rayleigh $a0 0.0 0.0 $a1

# moving load: 200 kN at 25 m/s along the girder, a hat-shaped Path series per node
set P 2.0e5; set v 25.0; set dt 0.01
set tEnd [expr {$nSpan * $L / $v}]
set tdx [expr {$dx / $v}]
for {set i 0} {$i <= $nG} {incr i} {
  set n [expr {$i + 1}]
  set ti [expr {$i * $tdx}]
  set ts [list [expr {$ti - $tdx}] $ti [expr {$ti + $tdx}]]
  set vs {0.0 1.0 0.0}
  if {$i == 0} { set ts [list $ti [expr {$ti + $tdx}]]; set vs {1.0 0.0} }
  if {$i == $nG} { set ts [list [expr {$ti - $tdx}] $ti]; set vs {0.0 1.0} }
  timeSeries Path [expr {10 + $n}] -time $ts -values $vs -factor [expr {-$P}]
  pattern Plain [expr {10 + $n}] [expr {10 + $n}] { load $n 0.0 0.0 1.0 0.0 0.0 0.0 }
}
recorder Node -file $out/girder_disp.out -time -precision 12 -node 4 7 10 13 16 -dof 3 disp
recorder Node -file $out/girder_accel.out -time -precision 12 -node 4 10 16 -dof 3 accel
recorder Node -file $out/pier_top.out -time -precision 12 -node 111 112 -dof 1 2 3 disp
recorder Element -file $out/pier_force.out -time -precision 12 -ele 101 102 force
recorder Element -file $out/bearing_force.out -time -precision 12 -ele 301 310 force

wipeAnalysis
constraints Transformation
numberer RCM
system UmfPack
test NormDispIncr 1.0e-10 20
algorithm Newton
integrator Newmark 0.5 0.25
analysis Transient
set nSteps [expr {int(round(($tEnd + 1.0) / $dt))}]
set ok [analyze $nSteps $dt]
puts "frame_pdelta_transformation: analyze $ok"
if {$ok != 0} { error "transient stage failed" }
