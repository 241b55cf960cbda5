# A deck on columns joined by rigidLink beam under constraints Penalty (large penalty
# numbers, as users set them), gravity then a lateral load; and rigidLink bar for a
# strut (translations only).
set out [lindex $argv 0]; file mkdir $out
wipe
model BasicBuilder -ndm 3 -ndf 6
foreach k {1 2 3} x {0.0 8.0 16.0} {
  node $k $x 0.0 0.0; fix $k 1 1 1 1 1 1
  node [expr {10 + $k}] $x 0.0 6.0
  node [expr {20 + $k}] $x 0.0 6.8
  rigidLink beam [expr {20 + $k}] [expr {10 + $k}]
}
node 30 8.0 3.0 6.8
fix 30 0 0 0 1 1 1
rigidLink bar 22 30
geomTransf Linear 1 1 0 0
geomTransf Linear 2 0 0 1
foreach k {1 2 3} { element elasticBeamColumn $k $k [expr {10 + $k}] 1.2 3.0e10 1.25e10 0.2 0.1 0.1 1 }
element elasticBeamColumn 21 21 22 2.0 3.0e10 1.25e10 0.5 0.4 2.0 2
element elasticBeamColumn 22 22 23 2.0 3.0e10 1.25e10 0.5 0.4 2.0 2
uniaxialMaterial Elastic 1 5.0e7
node 31 8.0 3.0 0.0; fix 31 1 1 1 1 1 1
element twoNodeLink 30 31 30 -mat 1 1 1 -dir 1 2 3
pattern Plain 1 Linear { foreach n {21 22 23} { load $n 0 0 -8.0e5 0 0 0 }; load 22 0 2.0e5 0 0 0 0 }
constraints Penalty 1.0e14 1.0e14
numberer RCM; system UmfPack
test NormDispIncr 1e-12 10; algorithm Newton; integrator LoadControl 0.5
analysis Static
if {[analyze 2] != 0} { error "failed" }
set f [open $out/result.out w]
foreach n {11 12 13 21 22 23 30} { puts $f [nodeDisp $n] }
foreach e {1 2 3} { puts $f [eleResponse $e localForce] }
close $f
