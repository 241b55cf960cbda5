# Trains as data and trainLoad (docs/trains.md): the HSLM-A trains, the seven-span moving load
# through trainLoad against its per-node Path series, and a simply supported beam under one
# moving force and under a regular train at resonance against the closed-form modal series
# (Frýba; Newmark, no damping).
source testlib.tcl
set ax [trainAxles HSLM-A1]
assertClose "HSLM-A1: 50 axles" [expr {[llength $ax] / 2}] 50 0 0
assertClose "HSLM-A1: last axle at 397.525 m" [lindex $ax end-1] 397.525 1e-12
assertClose "HSLM-A1: 170 kN" [lindex $ax 1] 170000.0 1e-12
set ax [trainAxles HSLM-A10]
assertClose "HSLM-A10: 36 axles, the last at 388.525 m" [lindex $ax end-1] 388.525 1e-12
expectError "unknown train" {trainAxles ICE9} "*trainAxles: cannot open train file 'ICE9'*HSLM-A1 to HSLM-A10 or a file*"
set f [open $::outDir/bad_train.txt w]; puts $f "0 1e5\n3 1e5\n2 1e5"; close $f
expectError "unsorted train file" {trainAxles $::outDir/bad_train.txt} "*train file '*bad_train.txt' line 3: x must increase*"

# 1. The seven-span moving load (examples/bridge/seven_span.tcl: 4 axles of 40 kN per wheel at
#    0, 2.5, 17.5, 20 m, 20 m/s, one hat-shaped Path series per rail node) through trainLoad.
source [file join .. .. examples bridge seven_span_model.tcl]
set f [open $::outDir/four_axles.txt w]; puts $f "0 40000\n2.5 40000\n17.5 40000\n20 40000"; close $f
proc sevenSpan {how nSteps} {
  global nRail le midNodes
  buildSevenSpan 0.6
  set V 20.0; set P 40000.0; set axles {0.0 2.5 17.5 20.0}
  if {$how eq "path"} {
    sevenSpanPathLoads $axles $V $P
  } else {
    foreach base {10000 20000} tag {1 2} {
      set line {}
      for {set i 0} {$i <= $nRail} {incr i} { lappend line [expr {$base + $i}] }
      trainLoad $tag -train $::outDir/four_axles.txt -speed $V -nodes $line -dof 3
    }
  }
  constraints Transformation; numberer RCM; system UmfPack
  test NormUnbalance 1.0e-2 10; algorithm Newton; integrator Newmark 0.5 0.25
  analysis Transient
  set h {}
  for {set k 0} {$k < $nSteps} {incr k} {
    if {[analyze 1 0.001] != 0} { error "seven span ($how): step $k failed" }
    lappend h [lmap n $midNodes {nodeDisp $n 3}]
  }
  return $h
}
set hp [sevenSpan path 1500]
set ht [sevenSpan train 1500]
set worst 0.0; set scale 0.0
foreach rp $hp rt $ht { foreach a $rp b $rt { set worst [expr {max($worst, abs($a - $b))}]; set scale [expr {max($scale, abs($a))}] } }
puts "seven-span moving load: trainLoad vs per-node Path series, largest difference [format %.2e $worst] of [format %.3e $scale] m"
assertTrue "seven-span moving load: the same histories through trainLoad" {$worst <= 1e-9 * $scale}

# 2. A simply supported beam, L 20 m, EI and m of a small concrete deck, against the modal
#    series y(L/2, t) = Σ q_n sin(nπ/2), q_n from each axle's closed form (undamped, force on the
#    beam for 0 <= v t' <= L, free vibration after).
set L 20.0; set E 3.0e10; set I 1.5; set A 6.0; set mbar 15000.0; set ne 40
set EI [expr {$E * $I}]
set pi [expr {acos(-1)}]
proc omega {n} { global pi L EI mbar; expr {($n * $pi / $L) ** 2 * sqrt($EI / $mbar)} }
# q_n(t) for one force P entering at t = 0 (Frýba): forced while on the beam, then free.
proc qn {n P v t} {
  global pi L mbar
  if {$t <= 0} { return 0.0 }
  set w [omega $n]; set W [expr {$n * $pi * $v / $L}]
  set c [expr {2.0 * $P / ($mbar * $L) / ($w * $w - $W * $W)}]
  set T [expr {$L / $v}]
  if {$t <= $T} { return [expr {$c * (sin($W * $t) - $W / $w * sin($w * $t))}] }
  set q0 [expr {$c * (sin($W * $T) - $W / $w * sin($w * $T))}]
  set dq0 [expr {$c * ($W * cos($W * $T) - $W * cos($w * $T))}]
  set s [expr {$t - $T}]
  return [expr {$q0 * cos($w * $s) + $dq0 / $w * sin($w * $s)}]
}
proc midSeries {axles v t} {
  global pi
  set y 0.0
  foreach {d P} $axles {
    for {set n 1} {$n <= 15} {incr n 2} {
      set y [expr {$y + [qn $n $P $v [expr {$t - $d / $v}]] * sin($n * $pi / 2)}]
    }
  }
  return $y
}
proc beamRun {trainFile v nSteps dt} {
  global L E A I mbar ne
  wipe
  model basic -ndm 2 -ndf 3
  for {set i 0} {$i <= $ne} {incr i} { node [expr {$i + 1}] [expr {$L * $i / $ne}] 0.0 }
  fix 1 1 1 0; fix [expr {$ne + 1}] 0 1 0
  geomTransf Linear 1
  for {set i 1} {$i <= $ne} {incr i} { element elasticBeamColumn $i $i [expr {$i + 1}] $A $E $I 1 -mass $mbar -cMass }
  set line {}
  for {set i 1} {$i <= $ne + 1} {incr i} { lappend line $i }
  trainLoad 1 -train $trainFile -speed $v -nodes $line -dof 2
  constraints Plain; numberer RCM; system UmfPack
  test NormDispIncr 1e-14 5; algorithm Linear; integrator Newmark 0.5 0.25
  analysis Transient
  set h {}
  for {set k 1} {$k <= $nSteps} {incr k} {
    analyze 1 $dt
    lappend h [list [getTime] [nodeDisp [expr {$ne / 2 + 1}] 2]]
  }
  return $h
}
proc compareSeries {label trainFile axles v nSteps dt} {
  set worst 0.0; set peak 0.0
  foreach r [beamRun $trainFile $v $nSteps $dt] {
    lassign $r t y
    # the FE load acts downwards (-dof 2): the series' positive P is a downward force
    set ys [expr {-[midSeries $axles $v $t]}]
    set worst [expr {max($worst, abs($y - $ys))}]
    set peak [expr {max($peak, abs($ys))}]
  }
  puts "$label: FE vs modal series, largest difference [format %.3e $worst] of a peak [format %.3e $peak] m ([format %.2f [expr {100 * $worst / $peak}]] %)"
  assertTrue "$label: within 1 % of the peak" {$worst <= 0.01 * $peak}
  return $peak
}
set f [open $::outDir/one_axle.txt w]; puts $f "0 100000"; close $f
set T1 [expr {2 * $pi / [omega 1]}]
compareSeries "one force at 30 m/s" $::outDir/one_axle.txt {0 100000} 30.0 [expr {int(1.5 * $L / 30.0 / 5e-4)}] 5e-4
# a regular train of 8 axles spaced D at the first resonance v = f0 D
set D 12.0; set f0 [expr {1.0 / $T1}]; set vres [expr {$f0 * $D}]
set f [open $::outDir/regular.txt w]; set axles {}
for {set k 0} {$k < 8} {incr k} { puts $f "[expr {$k * $D}] 100000"; lappend axles [expr {$k * $D}] 100000 }
close $f
set peakRes [compareSeries "8 axles at resonance ([format %.1f $vres] m/s)" $::outDir/regular.txt $axles $vres [expr {int(($L + 7 * $D) / $vres / 5e-4)}] 5e-4]
set peakOff [compareSeries "8 axles off resonance ([format %.1f [expr {0.8 * $vres}]] m/s)" $::outDir/regular.txt $axles [expr {0.8 * $vres}] [expr {int(($L + 7 * $D) / (0.8 * $vres) / 5e-4)}] 5e-4]
assertTrue "resonance builds up (peak [format %.2e $peakRes] vs [format %.2e $peakOff] off resonance)" {$peakRes > 1.5 * $peakOff}
done
