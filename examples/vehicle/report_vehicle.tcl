# Report of examples/vehicle/compare_cts_bpts (args: outDir speed wheelsetNets): run summary
# next to the paper's wall times, history differences, unbalance norms at t = 0.5, 1.5, 2.5 s
# (Tables 7-8), training metrics, per-wheel peak Y/Q and dQ/Q0, car-body peak accelerations,
# the lateral motion's period; PNGs (Figs. 15-16) with gnuplot when available.
set out [lindex $argv 0]
set speed [lindex $argv 1]
set wsnets [lindex $argv 2]
set runs {cts bp_reuse bp_own}
if {[file isdirectory $out/bp_exact]} { lappend runs bp_exact }
if {[file isdirectory $out/bp_tread]} { lappend runs bp_tread }
set label(cts) "CTS"
set label(bp_reuse) "BPTS, wheelset networks reused"
set label(bp_own) "BPTS, vehicle-trained networks"
set label(bp_exact) "BPTS, vehicle-trained stiffness, exact damping"
set label(bp_tread) "BPTS, tread stiffness networks (≤ 0.15 rad; CTS beyond), exact damping"
# the paper's wall times (§3.4; CTS / BPTS, run length not stated)
set paper(30) {11508 8264}
set paper(50) {16528 13004}

source [file join [file dirname [info script]] .. common records.tcl]
proc slurp {file} {
  if {![file exists $file]} { return "" }
  set f [open $file]; set t [read $f]; close $f; return $t
}
# rows of b at the times of a (b may hold extra sub-step rows)
proc atTimesOf {a b} {
  set at {}
  foreach row $b { dict set at [format %.4f [lindex $row 0]] $row }
  set r {}
  foreach row $a {
    set k [format %.4f [lindex $row 0]]
    if {[dict exists $at $k]} { lappend r [list $row [dict get $at $k]] }
  }
  return $r
}
# steps iterations perStep retried substepped wall failure fallbacks abandoned exitStatus, from
# the run's run_summary.tcl (written by ml95.tcl) and its exit status (compare_cts_bpts).
proc summary {dir} {
  set status [expr {[file exists $dir/exit_status] ? [string trim [slurp $dir/exit_status]] : "?"}]
  if {![file exists $dir/run_summary.tcl]} {
    return [list 0 0 0 0 0 0 "no run summary (exit status $status)" 0 0 $status 0 0]
  }
  set d [string trim [slurp $dir/run_summary.tcl]]
  set steps [dict get $d steps]
  set failure [expr {[dict get $d failedStep] ? "step [dict get $d failedStep] did not converge" : ""}]
  return [list $steps [dict get $d iterations] [format %.2f [expr {double([dict get $d iterations]) / max(1, $steps)}]] \
      [dict get $d retries] [dict get $d substepped] [format %.1f [dict get $d wall]] $failure \
      [dict get $d fallbackSteps] [dict get $d abandonedIterations] $status \
      [expr {[dict exists $d bpForms] ? [dict get $d bpForms] : 0}] [expr {[dict exists $d domainForms] ? [dict get $d domainForms] : 0}]]
}
foreach v $runs { set S($v) [summary $out/$v] }

set md [open $out/report.md w]
puts $md "# CTS vs BPTS: the ML95 vehicle over the seven-span bridge at $speed m/s\n"
puts $md "Produced by `examples/vehicle/compare_cts_bpts` ([clock format [clock seconds] -format %Y-%m-%d]); the model is `examples/vehicle/ml95.tcl` (assumptions in its header and docs/vehicle.md). Every step converges to 0.1 N; a BPTS step that 25 BP iterations do not converge is redone with the CTS (`-fallback 25`) and counted; a step Newton does not converge is retried with a line search, then in 2, 4, 8 sub-steps (counted), and a step none of them converges ends the run. Reused networks: `$wsnets.left|right` (virtual layout)."
set head "| | [join [lmap v $runs {set label($v)}] { | }] |"
puts $md "\n$head\n|---[string repeat |--- [llength $runs]]|"
foreach {name idx} {"exit status" 9 "steps" 0 "Newton iterations (converged attempts)" 1 "iterations per step" 2 "steps redone with the CTS (fallback)" 7 "iterations of the abandoned BP attempts" 8 "steps retried with a line search" 3 "steps sub-stepped" 4 "BP tangent formations (all wheels)" 10 "CTS formations outside the networks' domain" 11 "wall time \[s\]" 5} {
  puts $md "| $name | [join [lmap v $runs {lindex $S($v) $idx}] { | }] |"
}
lassign $S(cts) cs - - - - cw
set row "| wall time per step / CTS | 1"
foreach v [lrange $runs 1 end] {
  lassign $S($v) bs - - - - bw
  append row " | [expr {$cs > 0 && $bs > 0 ? [format %.3f [expr {($bw / $bs) / ($cw / $cs)}]] : "-"}]"
}
puts $md "$row |"
if {[info exists paper($speed)]} {
  lassign $paper($speed) pc pb
  set pad [string repeat " |" [expr {[llength $runs] - 2}]]
  puts $md "| paper: wall time \[s\] (CTS, BPTS) | $pc | $pb |$pad"
  puts $md "| paper: BPTS / CTS | 1 | [format %.3f [expr {double($pb) / $pc}]] |$pad"
}
foreach v $runs { if {[lindex $S($v) 6] ne ""} { puts $md "\n$label($v): [lindex $S($v) 6]." } }
set txt [slurp $out/cts.log]
foreach pat {{ml95: static wheel loads[^\n]*} {ml95: sum of wheel loads[^\n]*} {ml95: time in element state[^\n]*}} {
  if {[regexp $pat $txt line]} { puts $md "\n`[string range $line 6 end]` (CTS run)" }
}

# --- timing: the CTS and the vehicle-trained BPTS rerun back to back into $out/timing_cts and
# $out/timing_bp_own (ml95.tcl run folders; by hand, with nothing else running) ---
proc phases {dir} {
  set d [string trim [slurp $dir/run_summary.tcl]]
  return [lmap k {elementSeconds residualSeconds tangentSeconds solveSeconds commitSeconds} {format %.2f [dict get $d $k]}]
}
if {[file exists $out/timing_cts/run_summary.tcl] && [file exists $out/timing_bp_own/run_summary.tcl]} {
  set timed {timing_cts CTS timing_bp_own "BPTS, vehicle-trained"}
  if {[file exists $out/timing_bp_exact/run_summary.tcl]} { lappend timed timing_bp_exact "BPTS, stiffness networks + exact damping" }
  if {[file exists $out/timing_bp_tread/run_summary.tcl]} { lappend timed timing_bp_tread "BPTS, tread networks + exact damping" }
  puts $md "\n## Run time, CTS and BPTS back to back\n"
  puts $md "The wall times above come from runs that shared the 2 cores with training and other runs. Rerun one after the other with nothing else running ([join [lmap {v n} $timed {set v "`$v`"}] {, }]; same networks):\n"
  puts $md "| | steps | iterations per step | wall time \[s\] | element \[s\] | residual \[s\] | tangent + capacitance LU \[s\] | solves \[s\] | commit \[s\] | ms per iteration | wall time per step / CTS |\n|---|---|---|---|---|---|---|---|---|---|---|"
  lassign [summary $out/timing_cts] s1 - - - - w1
  foreach {v name} $timed {
    lassign [summary $out/$v] st it per - - wall
    lassign [phases $out/$v] e res tan sol com
    set ratio [expr {$s1 > 0 && $st > 0 ? [format %.3f [expr {($wall / $st) / ($w1 / $s1)}]] : "-"}]
    puts $md "| $name | $st | $per | $wall | $e | $res | $tan | $sol | $com | [expr {$it > 0 ? [format %.3f [expr {1000.0 * $wall / $it}]] : "-"}] | $ratio |"
  }
  puts $md "\nThe paper's BPTS / CTS: [expr {[info exists paper($speed)] ? [format %.3f [expr {double([lindex $paper($speed) 1]) / [lindex $paper($speed) 0]}]] : "-"}]."
}

# --- histories ---
puts $md "\n## Histories, difference from the CTS (Figs. 15-16)\n"
puts $md "| run | quantity | steps compared | max abs diff | RMS diff | peak (CTS) |\n|---|---|---|---|---|---|"
foreach v [lrange $runs 1 end] {
  foreach {file col what unit} {wheelset1_left_disp.out 1 "wheelset 1, left wheel, lateral" m car_disp.out 1 "car body, lateral" m car_accel.out 1 "car body, lateral acceleration" m/s²} {
    set pairs [atTimesOf [readRows $out/cts/$file] [readRows $out/$v/$file]]
    set n 0; set mx 0.0; set s 0.0; set pk 0.0
    foreach p $pairs {
      lassign $p ra rb
      set x [lindex $ra $col]; set d [expr {abs($x - [lindex $rb $col])}]
      incr n; set mx [expr {max($mx, $d)}]; set s [expr {$s + $d * $d}]; set pk [expr {max($pk, abs($x))}]
    }
    puts $md "| $label($v) | $what \[$unit\] | $n | [format %.3e $mx] | [format %.3e [expr {$n ? sqrt($s / $n) : 0}]] | [format %.3e $pk] |"
  }
}

# --- the lateral motion: period from upward crossings of the mean of the last 2/3 of the run,
# counted only after the signal went below mean - amplitude/3 (so that ripple on a slow drift
# is not read as a period) ---
proc motion {rows col} {
  set n [llength $rows]
  if {$n < 10} { return [list "-" 0.0] }
  set part [lrange $rows [expr {$n / 3}] end]
  set xs [lmap r $part {lindex $r $col}]
  set mean [expr {[tcl::mathop::+ {*}$xs] / [llength $xs]}]
  set amp [expr {max([tcl::mathfunc::max {*}$xs] - $mean, $mean - [tcl::mathfunc::min {*}$xs])}]
  set cross {}; set armed 0; set prev {}
  foreach r $part {
    lassign $r t x
    set x [lindex $r $col]
    if {$x < $mean - $amp / 3} { set armed 1 }
    if {$armed && $prev ne "" && [lindex $prev 1] < $mean && $x >= $mean} {
      lassign $prev tp xp
      lappend cross [expr {$tp + ($t - $tp) * ($mean - $xp) / ($x - $xp)}]
      set armed 0
    }
    set prev [list $t $x]
  }
  if {[llength $cross] < 2} { return [list "-" $amp] }
  return [list [expr {([lindex $cross end] - [lindex $cross 0]) / ([llength $cross] - 1)}] $amp]
}
puts $md "\n## What the vehicle does (CTS run)\n"
puts $md "| body | peak lateral \[mm\] | period of the lateral motion over the last 2/3 of the run \[s\] | wavelength V·T \[m\] | amplitude about its mean \[mm\] |\n|---|---|---|---|---|"
foreach {file col what} {wheelset1_left_disp.out 1 "wheelset 1 (left wheel)" wheelsets_lateral.out 4 "wheelset 4" bogies_disp.out 1 "front bogie" car_disp.out 1 "car body"} {
  set rows [readRows $out/cts/$file]
  if {![llength $rows]} { continue }
  set pk [tcl::mathfunc::max {*}[lmap r $rows {expr {abs([lindex $r $col])}}]]
  lassign [motion $rows $col] T amp
  puts $md "| $what | [format %.3f [expr {$pk * 1e3}]] | [expr {$T eq "-" ? "- (less than a period)" : [format %.3f $T]}] | [expr {$T eq "-" ? "-" : [format %.1f [expr {$speed * $T}]]}] | [format %.3f [expr {$amp * 1e3}]] |"
}

# --- safety-related peaks: Y/Q and dQ/Q0 per wheel, car-body accelerations ---
puts $md "\n## Per wheel: peak Y/Q and dQ/Q0 (CTS run; instantaneous, no sliding mean)\n"
set loads {}
regexp {static wheel loads \(N, L1 R1 L2 R2 L3 R3 L4 R4\): ([^\n]*)} $txt -> loads
set qp [readRows $out/cts/QP.out]
puts $md "| wheel | static load Q0 \[N\] | peak abs Y/Q | at t \[s\] | peak abs dQ/Q0 | at t \[s\] |\n|---|---|---|---|---|---|"
set names {L1 R1 L2 R2 L3 R3 L4 R4}
for {set w 0} {$w < 8} {incr w} {
  set q0 [lindex $loads $w]
  if {$q0 eq "" || ![llength $qp]} { break }
  set yq 0.0; set tyq 0; set dq 0.0; set tdq 0
  foreach r $qp {
    set ratio [lindex $r [expr {1 + 2 * $w}]]; set P [lindex $r [expr {2 + 2 * $w}]]
    if {abs($ratio) > $yq} { set yq [expr {abs($ratio)}]; set tyq [lindex $r 0] }
    set d [expr {abs($P - $q0) / $q0}]
    if {$d > $dq} { set dq $d; set tdq [lindex $r 0] }
  }
  puts $md "| [lindex $names $w] | $q0 | [format %.4f $yq] | $tyq | [format %.4f $dq] | $tdq |"
}
set acc [readRows $out/cts/car_accel.out]
if {[llength $acc]} {
  set ay 0.0; set az 0.0
  foreach r $acc { set ay [expr {max($ay, abs([lindex $r 1]))}]; set az [expr {max($az, abs([lindex $r 2]))}] }
  puts $md "\nCar body (at its CG, unfiltered): peak lateral acceleration [format %.4f $ay] m/s², peak vertical [format %.4f $az] m/s². (Raw peaks; the verdict with the filters, sliding means and limits is `examples/vehicle/safety_report.tcl`, docs/safety.md.)"
}

# --- convergence, Tables 7-8 ---
puts $md "\n## Unbalance norm per iteration (paper Tables 7-8)\n"
puts $md "| t \[s\] | run | norms \[N\] |\n|---|---|---|"
foreach t {0.500 1.500 2.500} {
  foreach v $runs {
    set line ""
    foreach row [readRows $out/$v/unbalance_norms.out] { if {[lindex $row 0] eq $t} { set line [lrange $row 1 end] } }
    puts $md "| $t | $label($v) | [join [lmap x $line {format %.3g $x}] {, }] |"
  }
}

# --- training ---
if {[file exists $out/training.own.txt]} {
  puts $md "\n## Training on the vehicle's samples\n"
  puts $md "Block error = ‖K̂ − K‖/‖K‖ of the stacked 12×18 \[∂R_w/∂u; ∂R_r/∂u\] (C likewise), median / 95th percentile; MAPE of Eq. (10) with true values below 1e-6 of the component's maximum left out. The stiffness-only networks (`-outputs K`) have no C: the exact damping is the kernel's.\n"
  puts $md "| networks | side | samples | train time \[s\] | MAPE dRw1/du1, dRr2/du2, dRr4/du16 | block error K | block error C |\n|---|---|---|---|---|---|---|"
  foreach {variant name} {own "stiffness and damping" exact "stiffness only" tread "stiffness only, tread states (≤ 0.15 rad)"} {
    if {![file exists $out/training.$variant.txt]} { continue }
    set f [open $out/training.$variant.txt]
    while {[gets $f line] >= 0} {
      lassign $line side r
      lassign [dict get $r blockError] k50 k95 c50 c95
      set cErr [expr {$c50 eq "" ? "exact" : "[format %.3f $c50] / [format %.3f $c95]"}]
      puts $md "| $name | $side | [dict get $r samples] | [format %.0f [dict get $r seconds]] | [join [lmap m [dict get $r mape] {format %.3g%% $m}] {, }] | [format %.3f $k50] / [format %.3f $k95] | $cErr |"
    }
    close $f
  }
}

# --- plots ---
if {[auto_execok gnuplot] ne ""} {
  set gp [open $out/plots.gp w]
  puts $gp "set terminal pngcairo size 1200,900 font 'Sans,11'\nset grid\nset key top left\nset xlabel 'time \[s\]'"
  foreach {png file what} {fig15_wheelset1_left_lateral.png wheelset1_left_disp.out "wheelset 1, left wheel: lateral displacement \[mm\]" fig16_car_body_lateral.png car_disp.out "car body: lateral displacement \[mm\]"} {
    set p "'$out/cts/$file' using 1:(\$2*1e3) with lines lw 4 lc rgb '#999999' title 'CTS'"
    foreach v [lrange $runs 1 end] {
      if {[file exists $out/$v/$file]} { append p ", '$out/$v/$file' using 1:(\$2*1e3) with lines lw 1 title '$label($v)'" }
    }
    puts $gp "set output '$out/$png'\nset title '$speed m/s'\nset ylabel '$what'\nplot $p"
  }
  puts $gp "set output '$out/lateral_all_bodies.png'\nset title 'CTS, $speed m/s'\nset ylabel 'lateral displacement \[mm\]'"
  puts $gp "plot '$out/cts/wheelsets_lateral.out' using 1:(\$2*1e3) with lines title 'wheelset 1', '' using 1:(\$5*1e3) with lines title 'wheelset 4', '$out/cts/bogies_disp.out' using 1:(\$2*1e3) with lines title 'front bogie', '$out/cts/car_disp.out' using 1:(\$2*1e3) with lines lw 2 title 'car body'"
  close $gp
  exec gnuplot $out/plots.gp
  puts $md "\n!\[Fig. 15\](fig15_wheelset1_left_lateral.png)\n\n!\[Fig. 16\](fig16_car_body_lateral.png)\n\n!\[all bodies\](lateral_all_bodies.png)"
}
close $md
