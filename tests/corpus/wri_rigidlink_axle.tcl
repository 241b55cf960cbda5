# The published wheelset (wri_published_wheelset.tcl) with the axle as OpenSees users also
# write it: the wheel nodes tied to the axle centre by rigidLink beam (constrained nodes with
# arms of 0.75 m carrying the contact forces), the pitch held by fix,
# Transformation, numberer Plain, BandGeneral; a static stage (gravity and a small lateral
# push, x and yaw held by sp in a Linear pattern: a static wheel has no creep), then 20 m/s.
# Built-in S1002/UIC60 profiles (the published ML95/UIC50 files are not shipped).
# argv: outDir ?nSteps?
set out [lindex $argv 0]
set nSteps [expr {[llength $argv] > 1 ? [lindex $argv 1] : 1000}]
file mkdir $out
wipe
model basic -ndm 3 -ndf 6

# rails
set Nnode 200; set zr 0.15; set wb 1.505; set Lele 0.6
set NodeIDLeft {}; set NodeIDRight {}
for {set i 1} {$i <= $Nnode} {incr i} {
  node [expr {$i + 10000}] [expr {($i - 1) * $Lele}] [expr {$wb / 2}] [expr {-$zr}]
  lappend NodeIDLeft [expr {$i + 10000}]
  node [expr {$i + 50000}] [expr {($i - 1) * $Lele}] [expr {-$wb / 2}] [expr {-$zr}]
  lappend NodeIDRight [expr {$i + 50000}]
  fix [expr {$i + 10000}] 1 1 1 1 1 1
  fix [expr {$i + 50000}] 1 1 1 1 1 1
}
set Er 2.06e11; set nuR 0.296
set Ar 7.745e-3; set Gr [expr {$Er / (1 + $nuR) / 2.0}]
set Jr 2.104e-6; set Irz 5.24e-6; set Iry 3.217e-5; set mrail 60.64
geomTransf Linear 2 0 0 1
for {set i 1} {$i < $Nnode} {incr i} {
  element elasticBeamColumn [expr {$i + 10000}] [expr {$i + 10000}] [expr {$i + 10001}] $Ar $Er $Gr $Jr $Iry $Irz 2 -mass $mrail
  element elasticBeamColumn [expr {$i + 50000}] [expr {$i + 50000}] [expr {$i + 50001}] $Ar $Er $Gr $Jr $Iry $Irz 2 -mass $mrail
}

# wheelset: wheel nodes on the rolling circles, axle ends, centre with the mass
set R0 0.43; set Mw 933; set Iwx 461.4; set Iwy 61.6; set Iwz 461.4
set x0 3.0; set y0 0.7523; set y1 0.90
node 1    $x0 $y0 [expr {$R0 - 2.0e-5}]
node 1001 $x0 [expr {-$y0}] [expr {$R0 - 2.0e-5}]
node 2001 $x0 0.0 [expr {$R0 - 2.0e-5}] -mass $Mw $Mw $Mw $Iwx $Iwy $Iwz
fix 2001 0 0 0 0 1 0
rigidLink beam 2001 1
rigidLink beam 2001 1001

set pVel 20.0
element WRI 100001 1    -rail {*}$NodeIDLeft  -v $pVel -side left  -r0 $R0 -railTop $zr
element WRI 200001 1001 -rail {*}$NodeIDRight -v $pVel -side right -r0 $R0 -railTop $zr

set g 9.801
timeSeries Linear 1
pattern Plain 2 1 { load 2001 0 0 [expr {-$Mw * $g}] 0 0 0 }
pattern Plain 4 1 { sp 2001 1 0.0; sp 2001 6 0.0 }
timeSeries Path 3 -time {0.0 0.01 0.02 0.200001 800.0} -values {0.0 0.0 2.48e-4 0.0 0.0}
pattern Plain 3 3 { load 2001 0 [expr {$Mw * $g}] 0 0 0 0 }

recorder Node -file $out/axle.out -time -precision 12 -node 2001 -dof 1 2 3 4 6 disp
recorder Node -file $out/wheels.out -time -precision 12 -node 1 1001 -dof 2 3 disp
recorder Element -file $out/contact.out -time -precision 12 -ele 100001 200001 globalForce

constraints Transformation
numberer Plain
system BandGeneral
test NormUnbalance 1.0e-3 20
algorithm Newton
integrator LoadControl 0.05
analysis Static
if {[analyze 20] != 0} { error "static stage failed" }
loadConst -time 0.0
remove loadPattern 4

wipeAnalysis
constraints Transformation
numberer Plain
system BandGeneral
test NormUnbalance 1.0e-3 20
algorithm Newton
integrator Newmark 0.5 0.25
analysis Transient
set ok [analyze $nSteps 0.001]
puts "wri_rigidlink_axle: analyze $ok"
if {$ok != 0} { error "transient stage failed" }
