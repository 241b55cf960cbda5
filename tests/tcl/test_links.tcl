# twoNodeLink shear distance and P-Delta against the closed forms of the spec (its cases
# verified on OpenSees): u_y = F/k + (1-s)^2 L^2 F / k_r, and lateral stiffness k + N/L.
source testlib.tcl
proc link {s opts} {
  wipe
  model BasicBuilder -ndm 3 -ndf 6
  node 1 0 0 0
  node 2 0 0 2.0
  fix 1 1 1 1 1 1 1
  fix 2 0 0 0 0 1 1   ;# local z = -X: only rx (the local-z rotation) free at J
  uniaxialMaterial Elastic 1 1.0e5   ;# shear k (local y)
  uniaxialMaterial Elastic 2 4.0e5   ;# rotation kr (local z)
  uniaxialMaterial Elastic 3 1.0e9   ;# axial
  element twoNodeLink 1 1 2 -mat 3 1 1 2 -dir 1 2 3 6 -shearDist $s $s {*}$opts
}
foreach s {0.0 0.3 0.5 1.0} {
  link $s {}
  timeSeries Linear 1
  pattern Plain 1 1 { load 2 0 100.0 0 0 0 0 }
  constraints Plain; numberer Plain; system UmfPack; test NormUnbalance 1e-9 5
  algorithm Newton; integrator LoadControl 1.0; analysis Static
  analyze 1
  # local x = Z, y = Y: lateral F along local y
  set want [expr {100.0/1.0e5 + (1-$s)**2 * 4.0 * 100.0 / 4.0e5}]
  assertClose "shearDist $s" [nodeDisp 2 2] $want 1e-9
}
# P-Delta: compression N -> lateral stiffness k + N/L (ratios 0 0 0 0), rotations fixed.
foreach P {-2.0e4 3.0e4} {
  link 0.5 {-pDelta 0 0 0 0}
  fix 2 0 0 0 1 0 0
  timeSeries Linear 1
  pattern Plain 1 1 [list load 2 0 100.0 $P 0 0 0]
  constraints Plain; numberer Plain; system UmfPack; test NormUnbalance 1e-10 20
  algorithm Newton; integrator LoadControl 1.0; analysis Static
  assertTrue "P-Delta converges" {[analyze 1] == 0}
  set N [expr {1.0e9 * [nodeDisp 2 3]}]
  assertClose "axial force" $N $P 1e-9
  assertClose "lateral stiffness k + N/L (N = $P)" [nodeDisp 2 2] [expr {100.0/(1.0e5 + $N/2.0)}] 1e-8
}
done
