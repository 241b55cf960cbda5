# A conical wheelset (tan g = $tanG, radius $r0) on two rigidly supported straight rails with
# circular crowns (radius $Rc), Kalker creep, axle load $axleLoad, statically shifted by $y0
# (yaw and spin held) and released at the start of the transient. Shared by the WRI tests.
# extra: options added to both WRI elements; %TAG% is replaced by the element tag.
proc buildConicalWheelset {tangent nRail tol maxIter {extra {}}} {
  global tanG r0 V Rc axleLoad y0
  wipe
  model BasicBuilder -ndm 3 -ndf 6
  set rails {}
  foreach side {1 -1} base {1000 2000} {
    set list {}
    for {set i 0} {$i <= $nRail} {incr i} {
      node [expr {$base + $i}] [expr {1.0 * $i}] [expr {$side * 0.75}] 0.0
      fix [expr {$base + $i}] 1 1 1 1 1 1
      lappend list [expr {$base + $i}]
    }
    lappend rails $list
  }
  set z [expr {$r0 - 2.0e-5}]   ;# 20 um overlap: the Hertz tangent is zero at first touch
  node 100 2.0 0.0 $z -mass 933 933 933 461.4 61.6 461.4
  node 101 2.0 0.75 $z
  node 102 2.0 -0.75 $z
  geomTransf Linear 1 0 0 1
  element elasticBeamColumn 1 100 101 0.0314 2.06e11 7.9e10 1.57e-4 7.85e-5 7.85e-5 1
  element elasticBeamColumn 2 100 102 0.0314 2.06e11 7.9e10 1.57e-4 7.85e-5 7.85e-5 1
  foreach tag {11 12} wheel {101 102} side {left right} list $rails {
    element WRI $tag $wheel -rail {*}$list -v $V -side $side -wheel conical $tanG \
        -railProfile circle $Rc -cant 0 -r0 $r0 -creep kalker -tangent $tangent \
        {*}[string map [list %TAG% $tag] $extra]
  }
  fix 100 1 0 0 0 0 0   ;# the wheelset runs at the prescribed speed
  timeSeries Constant 1
  pattern Plain 1 1 { load 100 0 0 [expr {-$axleLoad}] 0 0 0 }
  pattern Plain 2 1 { sp 100 2 $y0; sp 100 5 0.0; sp 100 6 0.0 }
  constraints Transformation; numberer RCM; system SparseGeneral
  test NormUnbalance 1e-6 30; algorithm Newton; integrator LoadControl 1.0
  analysis Static
  if {[analyze 1] != 0} { error "static preload failed" }
  set ::staticIters [testIter]
  loadConst -time 0.0
  remove loadPattern 2
  wipeAnalysis
  constraints Transformation; numberer RCM; system SparseGeneral
  test NormUnbalance $tol $maxIter; algorithm Newton; integrator Newmark 0.5 0.25
  analysis Transient
}
