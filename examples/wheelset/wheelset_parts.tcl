# The paper's wheelset as a proc, for models with several of them on the bridge of
# examples/bridge/seven_span_model.tcl (built first: zRail, leftRail, rightRail): the scaling
# benchmark (bench/low_rank_scaling.tcl) and the many-wheelset test
# (tests/tcl/test_low_rank_wheelsets.tcl). Call inside a load pattern (it adds the gravity loads).
#
# addWheelset k x0 ?wriOptions?: axle-centre node 100+10k at x = x0, wheel nodes +1 (left) / +2 (right),
# axle beams 90001+100k / 90002+100k (geomTransf 90), WRI elements 90011+100k / 90012+100k
# (CTS, Polach creep, 20 m/s, plus wriOptions); the axle centre is fixed longitudinally.
proc addWheelset {k x0 {wriOptions {}}} {
  global zRail leftRail rightRail
  set V 20.0; set r0 0.43; set yw 0.7523; set g 9.81
  set zw [expr {$zRail + $r0 - 0.0936e-3 - 2.0e-5}]
  set c [expr {100 + 10 * $k}]
  node $c $x0 0.0 $zw -mass 117.6 117.6 117.6 0.0 61.6 0.0
  node [expr {$c + 1}] $x0 $yw $zw -mass 407.7 407.7 407.7 0.0 0.0 0.0
  node [expr {$c + 2}] $x0 [expr {-$yw}] $zw -mass 407.7 407.7 407.7 0.0 0.0 0.0
  element elasticBeamColumn [expr {90001 + 100 * $k}] $c [expr {$c + 1}] 0.0314 2.06e11 7.9e10 1.57e-4 7.85e-5 7.85e-5 90
  element elasticBeamColumn [expr {90002 + 100 * $k}] $c [expr {$c + 2}] 0.0314 2.06e11 7.9e10 1.57e-4 7.85e-5 7.85e-5 90
  foreach side {left right} n [list [expr {$c + 1}] [expr {$c + 2}]] rail [list $leftRail $rightRail] off {11 12} {
    element WRI [expr {90000 + 100 * $k + $off}] $n -rail {*}$rail -v $V -side $side -r0 $r0 -E 2.06e11 \
        -nu 0.296 -mu 0.3 -creep polach -tangent CTS {*}$wriOptions
  }
  fix $c 1 0 0 0 0 0
  load $c 0 0 [expr {-117.6 * $g}] 0 0 0
  load [expr {$c + 1}] 0 0 [expr {-407.7 * $g}] 0 0 0
  load [expr {$c + 2}] 0 0 [expr {-407.7 * $g}] 0 0 0
}
