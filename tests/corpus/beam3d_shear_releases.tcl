# 3D beams with shear deformation (the Avy Avz form of elasticBeamColumn) and end releases
# (-releasez, -releasey), a grillage under point loads, consistent mass and an eigen analysis.
set out [lindex $argv 0]; file mkdir $out
wipe
model BasicBuilder -ndm 3 -ndf 6
foreach j {0 1 2} {
  for {set i 0} {$i <= 4} {incr i} { node [expr {10 * $j + $i + 1}] [expr {2.5 * $i}] [expr {2.0 * $j}] 0.0 }
  fix [expr {10 * $j + 1}] 1 1 1 1 0 0; fix [expr {10 * $j + 5}] 0 1 1 1 0 0
}
geomTransf Linear 1 0 0 1
geomTransf Linear 2 0 0 1
set E 3.0e10; set G 1.25e10
foreach j {0 1 2} {
  for {set i 1} {$i <= 4} {incr i} {
    set a [expr {10 * $j + $i}]
    element elasticBeamColumn $a $a [expr {$a + 1}] 0.3 $E $G 4.0e-3 2.5e-2 6.0e-3 0.25 0.25 1 -mass 750.0 -cMass
  }
}
foreach i {2 3 4} {
  element elasticBeamColumn [expr {100 + $i}] $i [expr {10 + $i}] 0.1 $E $G 1.0e-3 8.0e-4 5.0e-4 2 -releasez 3 -mass 250.0
  element elasticBeamColumn [expr {200 + $i}] [expr {10 + $i}] [expr {20 + $i}] 0.1 $E $G 1.0e-3 8.0e-4 5.0e-4 2 -releasey 1 -mass 250.0
}
pattern Plain 1 Linear { load 13 0 0 -1.0e5 0 0 0; load 3 0 0 -5.0e4 0 0 0; load 24 0 1.0e4 -2.0e4 0 0 0 }
constraints Plain; numberer RCM; system UmfPack
test NormUnbalance 1e-6 10; algorithm Linear; integrator LoadControl 1.0
analysis Static
analyze 1
set f [open $out/static.out w]
foreach n {3 13 23 24} { puts $f [nodeDisp $n] }
foreach e {12 103 203 204} { puts $f [eleResponse $e localForce] }
close $f
set f [open $out/eigen.out w]; puts $f [eigen 5]; close $f
