# The ML95 vehicle on rigid supports (wheelset centres fixed): the 18 natural frequencies of
# the car body and the two bogie frames from `eigen` (the model of examples/vehicle/ml95_model.tcl:
# lumped masses, rigidLink beam, zeroLength spring-dampers) against an independent assembly
# written here: three rigid bodies joined by point springs, solved by Jacobi rotations; and
# against closed forms for the modes that decouple exactly.
source testlib.tcl
source [file join .. .. examples vehicle ml95_model.tcl]

wipe
model BasicBuilder -ndm 3 -ndf 6
buildML95 0.0 0.0
constraints Transformation
set lambda [eigen 18]

# --- independent assembly -----------------------------------------------------------------
# Body DOFs q = (u, theta) at its CG; a point p of the body moves u + theta x r = B q,
# r = p - CG, B = [I | -[r]x]. A spring k (diagonal, global axes) between body a (point p)
# and body b: K_aa += Ba' k Ba, K_bb += Bb' k Bb, K_ab = K_ba' -= Ba' k Bb (a fixed body has
# no DOFs). Bodies: 0 car, 1 front bogie, 2 rear bogie.
namespace upvar ::ml95 k1 k1 k2 k2 carMass Mc carInertia Ic bogieMass mb bogieInertia Ib \
    r0 r0 yJournal d1 ySecondary d2 hBogie hb hCar hc hSecondary hs halfWheelbase l1 halfPivots l2
set n 18
proc zeros {n} { set r {}; for {set i 0} {$i < $n} {incr i} { lappend r [lrepeat $n 0.0] }; return $r }
set K [zeros $n]
proc Bmat {r} {
  lassign $r x y z
  # rows: displacement x, y, z of the point; columns: u1 u2 u3 th1 th2 th3
  return [list [list 1 0 0 0 $z [expr {-$y}]] [list 0 1 0 [expr {-$z}] 0 $x] [list 0 0 1 $y [expr {-$x}] 0]]
}
proc addSpring {a ra b rb k} {
  global K
  set bodies {}
  if {$a >= 0} { lappend bodies [list $a [Bmat $ra] 1.0] }
  if {$b >= 0} { lappend bodies [list $b [Bmat $rb] -1.0] }
  foreach P $bodies {
    lassign $P ia Ba sa
    foreach Q $bodies {
      lassign $Q ib Bb sb
      for {set i 0} {$i < 6} {incr i} {
        for {set j 0} {$j < 6} {incr j} {
          set s 0.0
          for {set d 0} {$d < 3} {incr d} {
            set s [expr {$s + [lindex $Ba $d $i] * [lindex $k $d] * [lindex $Bb $d $j]}]
          }
          set I [expr {6 * $ia + $i}]; set J [expr {6 * $ib + $j}]
          lset K $I $J [expr {[lindex $K $I $J] + $sa * $sb * $s}]
        }
      }
    }
  }
}
set xCar [expr {$l1 + $l2}]
foreach b {1 2} {
  set xb [expr {$xCar + ($b == 1 ? 1 : -1) * $l2}]
  foreach y [list $d2 [expr {-$d2}]] {
    addSpring 0 [list [expr {$xb - $xCar}] $y [expr {$hs - $hc}]] $b [list 0.0 $y [expr {$hs - $hb}]] $k2
  }
  foreach a {1 2} {
    set xw [expr {$xb + ($a == 1 ? 1 : -1) * $l1}]
    foreach y [list $d1 [expr {-$d1}]] {
      addSpring $b [list [expr {$xw - $xb}] $y [expr {$r0 - $hb}]] -1 {} $k1
    }
  }
}
set m [concat [list $Mc $Mc $Mc] $Ic [list $mb $mb $mb] $Ib [list $mb $mb $mb] $Ib]
# A = M^-1/2 K M^-1/2, symmetric; cyclic Jacobi rotations until the off-diagonal vanishes
set A [zeros $n]
for {set i 0} {$i < $n} {incr i} {
  for {set j 0} {$j < $n} {incr j} {
    lset A $i $j [expr {[lindex $K $i $j] / sqrt([lindex $m $i] * [lindex $m $j])}]
  }
}
proc offNorm {A n} {
  set s 0.0
  for {set i 0} {$i < $n} {incr i} { for {set j 0} {$j < $n} {incr j} {
    if {$i != $j} { set s [expr {$s + [lindex $A $i $j] ** 2}] } } }
  return [expr {sqrt($s)}]
}
set diagScale 0.0
for {set i 0} {$i < $n} {incr i} { set diagScale [expr {max($diagScale, abs([lindex $A $i $i]))}] }
set V [zeros $n]
for {set i 0} {$i < $n} {incr i} { lset V $i $i 1.0 }
for {set sweep 0} {$sweep < 50 && [offNorm $A $n] > 1e-15 * $diagScale} {incr sweep} {
  for {set p 0} {$p < $n - 1} {incr p} {
    for {set q [expr {$p + 1}]} {$q < $n} {incr q} {
      set apq [lindex $A $p $q]
      if {abs($apq) < 1e-300} { continue }
      set theta [expr {([lindex $A $q $q] - [lindex $A $p $p]) / (2.0 * $apq)}]
      set t [expr {($theta >= 0 ? 1.0 : -1.0) / (abs($theta) + sqrt($theta * $theta + 1.0))}]
      set c [expr {1.0 / sqrt($t * $t + 1.0)}]; set s [expr {$t * $c}]
      for {set k 0} {$k < $n} {incr k} {
        set akp [lindex $A $k $p]; set akq [lindex $A $k $q]
        lset A $k $p [expr {$c * $akp - $s * $akq}]
        lset A $k $q [expr {$s * $akp + $c * $akq}]
      }
      for {set k 0} {$k < $n} {incr k} {
        set apk [lindex $A $p $k]; set aqk [lindex $A $q $k]
        lset A $p $k [expr {$c * $apk - $s * $aqk}]
        lset A $q $k [expr {$s * $apk + $c * $aqk}]
      }
      for {set k 0} {$k < $n} {incr k} {
        set vkp [lindex $V $k $p]; set vkq [lindex $V $k $q]
        lset V $k $p [expr {$c * $vkp - $s * $vkq}]
        lset V $k $q [expr {$s * $vkp + $c * $vkq}]
      }
    }
  }
}
assertTrue "Jacobi converged" {[offNorm $A $n] <= 1e-15 * $diagScale}
set names {x y z roll pitch yaw}
set modes {}
for {set i 0} {$i < $n} {incr i} {
  # label: the body and DOF carrying the largest share of the mode's kinetic energy
  set best 0; set bv 0.0
  for {set k 0} {$k < $n} {incr k} {
    if {abs([lindex $V $k $i]) > $bv} { set bv [expr {abs([lindex $V $k $i])}]; set best $k }
  }
  set body [lindex {car bogie1 bogie2} [expr {$best / 6}]]
  lappend modes [list [lindex $A $i $i] "$body [lindex $names [expr {$best % 6}]]"]
}
set modes [lsort -real -index 0 $modes]

set pi [expr {acos(-1)}]
puts "mode  eigen (Hz)  independent (Hz)  dominant DOF"
foreach l $lambda md $modes {
  lassign $md w2 label
  puts [format "%4d  %10.5f  %10.5f        %s" [incr i0] [expr {sqrt($l) / (2 * $pi)}] [expr {sqrt($w2) / (2 * $pi)}] $label]
  assertClose "omega^2 of mode $i0 ($label)" $l $w2 1e-6
}

# --- closed forms of the exactly decoupled modes ------------------------------------------
# Bounce (car z with both bogies z in phase): M zc'' = -4 k2z (zc - zb),
# mb zb'' = -4 k1z zb - 2 k2z (zb - zc)  ->  M mb w^4 - (4 k2z mb + (4 k1z + 2 k2z) M) w^2 + 16 k1z k2z = 0
set k1z [lindex $k1 2]; set k2z [lindex $k2 2]
set a [expr {$Mc * $mb}]
set bq [expr {4 * $k2z * $mb + (4 * $k1z + 2 * $k2z) * $Mc}]
set cq [expr {16.0 * $k1z * $k2z}]
set disc [expr {sqrt($bq * $bq - 4 * $a * $cq)}]
set bounce [list [expr {($bq - $disc) / (2 * $a)}] [expr {($bq + $disc) / (2 * $a)}]]
# Bogie yaw in antiphase (no net force or moment on the car body):
# Izb psi'' = -(4 k1x d1^2 + 4 k1y l1^2 + 2 k2x d2^2) psi
set yawB [expr {(4 * [lindex $k1 0] * $d1 ** 2 + 4 * [lindex $k1 1] * $l1 ** 2 + 2 * [lindex $k2 0] * $d2 ** 2) / [lindex $Ib 2]}]
foreach {what w2} [list "car-body bounce" [lindex $bounce 0] "bogie bounce" [lindex $bounce 1] "bogie yaw (antiphase)" $yawB] {
  set nearest [lindex $lambda 0]
  foreach l $lambda { if {abs($l - $w2) < abs($nearest - $w2)} { set nearest $l } }
  puts [format "closed form %-22s %9.5f Hz, eigen %9.5f Hz" $what [expr {sqrt($w2) / (2 * $pi)}] [expr {sqrt($nearest) / (2 * $pi)}]]
  assertClose "$what from the closed form" $nearest $w2 1e-6
}
done
