# A user-style OpenSees model for `system WRIUmfPack` against OpenSees' own UmfPack: a 3D
# two-storey frame on yielding base springs (Steel01 zeroLength), a lateral sine load past
# yield, Newmark + Newton. The springs change the tangent in a few equations (the low-rank
# update) and the frame's rigid floor links need the Transformation handler.
#   OpenSees system_check.tcl system outFile
lassign $argv sys out
wipe
model BasicBuilder -ndm 3 -ndf 6
set h 3.0; set L 5.0
foreach {tag x y z} {1 0 0 0  2 5 0 0  3 0 5 0  4 5 5 0} {
  node $tag $x $y $z
  node [expr {$tag + 10}] $x $y $z
  fix $tag 1 1 1 1 1 1
  foreach lev {1 2} { node [expr {$tag + 10 * ($lev + 1)}] $x $y [expr {$lev * $h}] -mass 2000 2000 2000 10 10 10 }
}
uniaxialMaterial Steel01 1 3.0e4 4.0e7 0.05
uniaxialMaterial Elastic 2 1.0e12
foreach tag {1 2 3 4} {
  element zeroLength [expr {100 + $tag}] $tag [expr {$tag + 10}] -mat 1 1 2 2 2 2 -dir 1 2 3 4 5 6
}
geomTransf Linear 1 1 0 0
set e 200
foreach tag {1 2 3 4} {
  foreach lev {0 1} {
    set i [expr {$tag + 10 * ($lev + 1)}]
    element elasticBeamColumn [incr e] $i [expr {$i + 10}] 0.04 2.1e11 8.1e10 2e-4 1.3e-4 1.3e-4 1
  }
}
foreach lev {2 3} {
  node [expr {100 * $lev}] 2.5 2.5 [expr {($lev - 1) * $h}]
  fix [expr {100 * $lev}] 0 0 1 1 1 0
  foreach tag {1 2 3 4} { rigidLink beam [expr {100 * $lev}] [expr {$tag + 10 * $lev}] }
}
rayleigh 0.0 0.0 0.0 0.002
timeSeries Trig 1 0.0 10.0 0.5
pattern Plain 1 1 { load 200 8.0e4 3.0e4 0 0 0 2.0e4; load 300 1.2e5 4.0e4 0 0 0 3.0e4 }
constraints Transformation; numberer RCM; system $sys
test NormDispIncr 1e-10 30; algorithm Newton; integrator Newmark 0.5 0.25
analysis Transient
recorder Node -file $out -precision 15 -time -node 200 300 -dof 1 2 6 disp
set failed 0
for {set i 0} {$i < 400} {incr i} { if {[analyze 1 0.005] != 0} { set failed [expr {$i + 1}]; break } }
puts "system_check $sys: failed step $failed, ux(300) [nodeDisp 300 1]"
wipe
