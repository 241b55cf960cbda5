# The seven-span bridge model of Gu et al. (2022), Section 3.1 and Tables 1-2, as a proc
# shared by examples/bridge/seven_span.tcl and examples/wheelset/wheelset.tcl. The reading of
# every table value is documented in the header of seven_span.tcl.
#
# buildSevenSpan le0 ?spans? ?approach? -> defines the model (7 spans unless told: longer
# bridges of the same spans serve the scaling benchmark bench/low_rank_scaling.tcl); sets the
# globals
#   nRail (rail elements per rail), le (element length), zRail, yr, Ls, nSpan, nPer,
#   midNodes (girder mid-span nodes), leftRail / rightRail (rail node tags in increasing x),
#   nApproach (rail elements of each approach).
# approach [m, default 0]: the rails run on that far beyond both abutments, on the same
# fasteners to fixed ground nodes at the slab's height (an embankment with a rigid track bed),
# so that a train can start and end off the bridge (docs/vehicle.md §6). Approach nodes: left
# rail 30000 + j before the bridge (x = −j le) and 50000 + j after it, right rail 40000 + j and
# 60000 + j; ground nodes those + 100000.
proc buildSevenSpan {le0 {spans 7} {approach 0}} {
  global nRail le zRail yr Ls nSpan nPer midNodes leftRail rightRail eleTag nApproach
  wipe
  model BasicBuilder -ndm 3 -ndf 6

  set nSpan $spans
  set Ls 32.6
  set nPer [expr {int(round($Ls / $le0))}]
  set le [expr {$Ls / $nPer}]
  set yr 0.7525
  set zSlab 1.0
  set zRail [expr {$zSlab + 0.787}]
  set zBearTop -1.8
  set zBearBot [expr {$zBearTop - 0.2}]
  set zPierTop [expr {$zBearBot - 0.5}]
  set hPier 8.0
  set yBear 1.5

  # --- materials (uniaxialMaterial Elastic k c) ---
  uniaxialMaterial Elastic 1 2.0e7 5.0e4   ;# fastener x / y
  uniaxialMaterial Elastic 2 5.0e8 2.0e5   ;# fastener z
  uniaxialMaterial Elastic 3 1.0e7 2.5e4   ;# half fastener x / y (span joints)
  uniaxialMaterial Elastic 4 2.5e8 1.0e5   ;# half fastener z
  uniaxialMaterial Elastic 5 1.0e12 2.0e7  ;# fixed bearing
  uniaxialMaterial Elastic 6 7.65e5 5.0e4  ;# movable bearing (longitudinal)
  uniaxialMaterial Elastic 7 2.78e9 2.0e7  ;# vertical bearing
  uniaxialMaterial Elastic 8 5.0e5         ;# fastener roll (assumption, see header)
  uniaxialMaterial Elastic 9 2.5e5         ;# half fastener roll

  geomTransf Linear 1 0 0 1   ;# rails and girders: local y = Y, local z = Z
  geomTransf Linear 2 1 0 0   ;# piers: local y = -Y, local z = X

  set Er 2.059e11; set Eg 4.4e10; set Ep 3.45e10
  set Gr [expr {$Er / 2.6}]; set Gg [expr {$Eg / 2.4}]; set Gp [expr {$Ep / 2.4}]

  # --- rails: nodes 10000+i (left, +y) and 20000+i (right, -y) ---
  set nRail [expr {$nSpan * $nPer}]
  for {set i 0} {$i <= $nRail} {incr i} {
    set x [expr {$i * $le}]
    node [expr {10000 + $i}] $x $yr $zRail
    node [expr {20000 + $i}] $x [expr {-$yr}] $zRail
  }
  set eleTag 1
  for {set i 0} {$i < $nRail} {incr i} {
    foreach base {10000 20000} {
      element elasticBeamColumn $eleTag [expr {$base + $i}] [expr {$base + $i + 1}] \
          7.67e-3 $Er $Gr 2.104e-6 3.038e-5 5.123e-6 1 -mass 60.21
      incr eleTag
    }
  }

  # --- girders, slab nodes, fasteners ---
  set midNodes {}
  for {set s 0} {$s < $nSpan} {incr s} {
    for {set j 0} {$j <= $nPer} {incr j} {
      set i [expr {$s * $nPer + $j}]
      set x [expr {$i * $le}]
      set g [expr {100000 + $s * 1000 + $j}]
      node $g $x 0 0
      foreach side {1 2} y [list $yr [expr {-$yr}]] {
        set slab [expr {100000 * (2 + $side) + $s * 1000 + $j}]
        node $slab $x $y $zSlab
        rigidLink beam $g $slab
        set rail [expr {10000 * $side + $i}]
        set joint [expr {($j == 0 && $s > 0) || ($j == $nPer && $s < $nSpan - 1)}]
        set mxy [expr {$joint ? 3 : 1}]
        set mz [expr {$joint ? 4 : 2}]
        set mr [expr {$joint ? 9 : 8}]
        # local x = +Z (slab to rail), local y = Y, local z = -X: dirs z, y, x, roll
        element twoNodeLink $eleTag $slab $rail -mat $mz $mxy $mxy $mr -dir 1 2 3 6
        incr eleTag
      }
      if {$j > 0} {
        element elasticBeamColumn $eleTag [expr {$g - 1}] $g 8.343 $Eg $Gg 16.815 9.0 69.282 1 -mass 20857.5
        incr eleTag
      }
    }
    lappend midNodes [expr {100000 + $s * 1000 + $nPer / 2}]
  }

  # --- piers: 600000 + p*10 + level (level 0 at the base) ---
  set nPierEle 4
  for {set p 1} {$p < $nSpan} {incr p} {
    set x [expr {$p * $Ls}]
    for {set k 0} {$k <= $nPierEle} {incr k} {
      node [expr {600000 + $p * 10 + $k}] $x 0 [expr {$zPierTop - $hPier + $k * $hPier / $nPierEle}]
    }
    fix [expr {600000 + $p * 10}] 1 1 1 1 1 1
    for {set k 0} {$k < $nPierEle} {incr k} {
      element elasticBeamColumn $eleTag [expr {600000 + $p * 10 + $k}] [expr {600000 + $p * 10 + $k + 1}] \
          15.86 $Ep $Gp 97.85 29.24 68.61 2 -mass 39650
      incr eleTag
    }
  }

  # --- bearings: two per girder end; 500000 + span*100 + end*10 + side*2 + (0 top, 1 bottom) ---
  for {set s 0} {$s < $nSpan} {incr s} {
    foreach end {0 1} {
      set j [expr {$end == 0 ? 0 : $nPer}]
      set g [expr {100000 + $s * 1000 + $j}]
      set x [expr {($s * $nPer + $j) * $le}]
      set p [expr {$s + $end}]   ;# pier index under this end (0 and 7 are abutments)
      foreach side {0 1} y [list $yBear [expr {-$yBear}]] {
        set top [expr {500000 + $s * 100 + $end * 10 + $side * 2}]
        set bot [expr {$top + 1}]
        node $top $x $y $zBearTop
        node $bot $x $y $zBearBot
        rigidLink beam $g $top
        if {$p == 0 || $p == $nSpan} {
          fix $bot 1 1 1 1 1 1
        } else {
          rigidLink beam [expr {600000 + $p * 10 + $nPierEle}] $bot
        }
        # local x = -Z (top to bottom), local y = Y, local z = x cross y = +X
        set mx [expr {$end == 0 ? 5 : 6}]
        element twoNodeLink $eleTag $top $bot -mat 7 5 $mx -dir 1 2 3
        incr eleTag
      }
    }
  }

  set leftRail {}; set rightRail {}
  for {set i 0} {$i <= $nRail} {incr i} {
    lappend leftRail [expr {10000 + $i}]
    lappend rightRail [expr {20000 + $i}]
  }

  # --- approaches: rails on fasteners to the ground beyond both abutments ---
  set nApproach [expr {$approach > 0 ? int(ceil($approach / $le)) : 0}]
  if {$nApproach > 9999} { error "buildSevenSpan: approach $approach m needs more than 9999 rail elements" }
  set L [expr {$nRail * $le}]
  foreach {side y railBase} [list left $yr 10000 right [expr {-$yr}] 20000] {
    set before [expr {$side eq "left" ? 30000 : 40000}]
    set after [expr {$side eq "left" ? 50000 : 60000}]
    set prevBefore $railBase
    set prevAfter [expr {$railBase + $nRail}]
    set head {}; set tail {}
    for {set j 1} {$j <= $nApproach} {incr j} {
      foreach {n x prev} [list [expr {$before + $j}] [expr {-$j * $le}] $prevBefore \
                               [expr {$after + $j}] [expr {$L + $j * $le}] $prevAfter] {
        node $n $x $y $zRail
        node [expr {$n + 100000}] $x $y $zSlab
        fix [expr {$n + 100000}] 1 1 1 1 1 1
        element twoNodeLink $eleTag [expr {$n + 100000}] $n -mat 2 1 1 8 -dir 1 2 3 6
        incr eleTag
        # the rail element in increasing x
        set ij [expr {$x < 0 ? [list $n $prev] : [list $prev $n]}]
        element elasticBeamColumn $eleTag {*}$ij 7.67e-3 $Er $Gr 2.104e-6 3.038e-5 5.123e-6 1 -mass 60.21
        incr eleTag
      }
      set prevBefore [expr {$before + $j}]
      set prevAfter [expr {$after + $j}]
      set head [linsert $head 0 [expr {$before + $j}]]
      lappend tail [expr {$after + $j}]
    }
    if {$side eq "left"} { set leftRail [concat $head $leftRail $tail] } else { set rightRail [concat $head $rightRail $tail] }
  }
}

# Moving constant wheel loads P (N) at speed V (m/s), axles at the offsets behind the first, as
# one hat-shaped Path series per rail node (linear interpolation between nodes; the way such
# crossings are usually scripted; trainLoad does the same, docs/trains.md). Patterns 1, 2, ….
proc sevenSpanPathLoads {axles V P} {
  global nRail le
  set tau [expr {$le / $V}]
  set pat 1
  for {set i 0} {$i <= $nRail} {incr i} {
    set x [expr {$i * $le}]
    set times {}; set values {}
    foreach d $axles {
      set t [expr {($x + $d) / $V}]
      lappend times [expr {$t - $tau}] $t [expr {$t + $tau}]
      lappend values 0.0 1.0 0.0
    }
    foreach base {10000 20000} {
      # the series's own tag inside the braces: OpenSees 3.8 requires one (docs/commands.md)
      pattern Plain $pat [list Path $pat -time $times -values $values] {
        load [expr {$base + $i}] 0 0 [expr {-$P}] 0 0 0
      }
      incr pat
    }
  }
}
