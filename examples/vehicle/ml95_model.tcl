# The ML95 trailer vehicle of Gu et al. (2022), Section 3.4 and Table 5, as procs shared by
# examples/vehicle/ml95.tcl and the vehicle tests. Every value and assumption is listed in
# the header of ml95.tcl and in docs/vehicle.md.
#
# buildML95 x0 zRail ?rails? ?wriOptions? ?perWheel? -> adds the vehicle to the current model:
#   x0       x of the rearmost wheelset (the vehicle runs towards +x; wheelset 1 leads)
#   zRail    height of the rail nodes (the running surface, -railTop 0)
#   rails    {leftRail rightRail} node lists: 8 WRI elements are created on them; an empty list
#            builds the vehicle on rigid supports instead (wheelset centres fixed, no wheel
#            nodes and no WRI: the suspension-frequency check)
#   wriOptions  WRI options for every wheel (speed, profiles, tangent, ...; -side is added)
#   perWheel  a command prefix called with (wheelset, side) that returns more options for that
#            wheel (its own -bp / -record files)
# Sets the global array ml95: car, bogies, centres, wheels (L1 R1 L2 R2 ...), wri (same
# order), journals, mass (total kg), wsX (x of each wheelset, leading first).
#
# Tags: car body 810000; bogie b (1 front, 2 rear) 820000+100b, its primary nodes +11..+14 and
# secondary nodes +21/+22; wheelset w (1..4, 1 leading) centre 830000+100w, wheels +1 (left)
# and +2 (right), axle journals +3/+4; car-body secondary nodes 810000+10b+1/2; elements from
# 900000; materials 91-96; transformation 90.
source [file join [file dirname [info script]] .. common numbers.tcl]

namespace eval ml95 {
  # Table 5 (per spring-damper, x y z) and the bodies of docs/vehicle.md §1.
  variable k1 {1.24e7 2.06e6 1.28e6}
  variable c1 {1.73e5 7.03e4 5.54e4}
  variable k2 {7.5e4 7.5e4 2.5e5}
  variable c2 {2.6e4 2.6e4 4.75e4}
  variable carMass 11160.0
  variable carInertia {14952.9 225365.4 224994.9}
  variable bogieMass 1982.0
  variable bogieInertia {1398.5 2667.0 2667.0}
  # wheelset: 933 kg, Ixx = Izz = 461.4, Iyy = 61.6 (Table 3), distributed as in the
  # wheelset example: 407.7 kg on each wheel node (2*407.7*0.7523^2 = 461.4), the rest and
  # the spin inertia on the axle centre
  variable wheelMass 407.7
  variable centreMass 117.6
  variable spinInertia 61.6
  variable r0 0.43
  variable yWheel 0.7523
  variable yJournal 0.90
  variable ySecondary 1.0
  variable hBogie 0.46
  variable hCar 1.849
  variable hSecondary 0.80
  variable halfWheelbase 1.05
  variable halfPivots 5.55
}

proc buildML95 {x0 zRail {rails {}} {wriOptions {}} {perWheel {}}} {
  global ml95
  namespace upvar ::ml95 k1 k1 c1 c1 k2 k2 c2 c2 carMass carMass carInertia carInertia \
      bogieMass bogieMass bogieInertia bogieInertia wheelMass wheelMass centreMass centreMass \
      spinInertia spinInertia r0 r0 yWheel yWheel yJournal yJournal ySecondary ySecondary \
      hBogie hBogie hCar hCar hSecondary hSecondary halfWheelbase halfWheelbase \
      halfPivots halfPivots
  foreach {name v} [list x0 $x0 zRail $zRail ySecondary $ySecondary] {
    if {![isFiniteNumber $v] || abs($v) >= 1e6} {
      error "buildML95: $name must be a finite number (m), got '$v'"
    }
  }
  array unset ml95
  set rigid [expr {[llength $rails] == 0}]
  foreach i {0 1 2} d {x y z} {
    uniaxialMaterial Elastic [expr {91 + $i}] [lindex $k1 $i] [lindex $c1 $i]
    uniaxialMaterial Elastic [expr {94 + $i}] [lindex $k2 $i] [lindex $c2 $i]
  }
  if {!$rigid} { geomTransf Linear 90 0 0 1 }
  set ele 900000
  set xCar [expr {$x0 + $halfWheelbase + $halfPivots}]
  set car 810000
  node $car $xCar 0.0 [expr {$zRail + $hCar}] -mass $carMass $carMass $carMass {*}$carInertia
  set ml95(car) $car
  set ml95(mass) [expr {$carMass + 2 * $bogieMass + 4 * (2 * $wheelMass + $centreMass)}]
  set ml95(bogies) {}; set ml95(centres) {}; set ml95(wheels) {}; set ml95(wri) {}
  set ml95(journals) {}; set ml95(wsX) {}
  set zAxle [expr {$zRail + $r0}]
  set zSec [expr {$zRail + $hSecondary}]
  foreach b {1 2} {
    set xb [expr {$xCar + ($b == 1 ? 1 : -1) * $halfPivots}]
    set bogie [expr {820000 + 100 * $b}]
    node $bogie $xb 0.0 [expr {$zRail + $hBogie}] -mass $bogieMass $bogieMass $bogieMass {*}$bogieInertia
    lappend ml95(bogies) $bogie
    # secondary: one spring-damper per side at (xb, +-ySecondary, hSecondary), rigid to both CGs
    foreach side {1 2} y [list $ySecondary [expr {-$ySecondary}]] {
      set nb [expr {$bogie + 20 + $side}]
      set nc [expr {$car + 10 * $b + $side}]
      node $nb $xb $y $zSec
      node $nc $xb $y $zSec
      rigidLink beam $bogie $nb
      rigidLink beam $car $nc
      element zeroLength [incr ele] $nb $nc -mat 94 95 96 -dir 1 2 3
    }
    foreach a {1 2} {
      set w [expr {2 * ($b - 1) + $a}]   ;# 1 leading ... 4 trailing
      set xw [expr {$xb + ($a == 1 ? 1 : -1) * $halfWheelbase}]
      lappend ml95(wsX) $xw
      set c [expr {830000 + 100 * $w}]
      if {$rigid} {
        node $c $xw 0.0 $zAxle
        fix $c 1 1 1 1 1 1
      } else {
        node $c $xw 0.0 $zAxle -mass $centreMass $centreMass $centreMass 0.0 $spinInertia 0.0
        node [expr {$c + 1}] $xw $yWheel $zAxle -mass $wheelMass $wheelMass $wheelMass 0.0 0.0 0.0
        node [expr {$c + 2}] $xw [expr {-$yWheel}] $zAxle -mass $wheelMass $wheelMass $wheelMass 0.0 0.0 0.0
        # the axle of the wheelset example: steel, 0.2 m solid
        element elasticBeamColumn [incr ele] $c [expr {$c + 1}] 0.0314 2.06e11 7.9e10 1.57e-4 7.85e-5 7.85e-5 90
        element elasticBeamColumn [incr ele] $c [expr {$c + 2}] 0.0314 2.06e11 7.9e10 1.57e-4 7.85e-5 7.85e-5 90
        # the speed is prescribed through the moving contact station
        fix $c 1 0 0 0 0 0
        lassign $rails left right
        foreach side {left right} wheel [list [expr {$c + 1}] [expr {$c + 2}]] rail [list $left $right] {
          set more [expr {$perWheel eq "" ? {} : [{*}$perWheel $w $side]}]
          element WRI [expr {$c + 10 + ($side eq "left" ? 1 : 2)}] $wheel -rail {*}$rail -side $side \
              -r0 $r0 {*}$wriOptions {*}$more
          lappend ml95(wheels) $wheel
          lappend ml95(wri) [expr {$c + 10 + ($side eq "left" ? 1 : 2)}]
        }
      }
      lappend ml95(centres) $c
      # primary: one spring-damper per axle box at (xw, +-yJournal, r0)
      foreach side {1 2} y [list $yJournal [expr {-$yJournal}]] {
        set nj [expr {$c + 2 + $side}]
        set nb [expr {$bogie + 10 + 2 * ($a - 1) + $side}]
        node $nj $xw $y $zAxle
        node $nb $xw $y $zAxle
        rigidLink beam $c $nj
        rigidLink beam $bogie $nb
        lappend ml95(journals) $nj
        element zeroLength [incr ele] $nj $nb -mat 91 92 93 -dir 1 2 3
      }
    }
  }
}

# Gravity on every mass of the vehicle (inside a pattern body).
proc ml95Gravity {g} {
  global ml95
  namespace upvar ::ml95 carMass carMass bogieMass bogieMass wheelMass wheelMass centreMass centreMass
  load $ml95(car) 0 0 [expr {-$carMass * $g}] 0 0 0
  foreach b $ml95(bogies) { load $b 0 0 [expr {-$bogieMass * $g}] 0 0 0 }
  foreach c $ml95(centres) {
    load $c 0 0 [expr {-$centreMass * $g}] 0 0 0
    load [expr {$c + 1}] 0 0 [expr {-$wheelMass * $g}] 0 0 0
    load [expr {$c + 2}] 0 0 [expr {-$wheelMass * $g}] 0 0 0
  }
}
