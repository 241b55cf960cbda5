# Report of compare_cts_bpts (args: outDir variant…): history differences, training metrics,
# unbalance norms at t = 0.5, 1.5, 2.5 s, iterations, fallbacks and run times; PNG plots with
# gnuplot when available.
set out [lindex $argv 0]
set variants [lrange $argv 1 end]
source [file join [file dirname [info script]] .. common records.tcl]
# Compare column col of b with a at a's times (b may hold extra sub-step rows).
proc diffStats {a b col} {
  set at {}
  foreach row $b { dict set at [format %.4f [lindex $row 0]] [lindex $row $col] }
  set n 0; set mx 0.0; set s 0.0; set peak 0.0; set first "-"
  foreach row $a {
    set k [format %.4f [lindex $row 0]]
    if {![dict exists $at $k]} { continue }
    set x [lindex $row $col]; set y [dict get $at $k]
    set d [expr {abs($x - $y)}]
    if {$first eq "-" && $d > $::departure} { set first [format %.3f [lindex $row 0]] }
    incr n
    set mx [expr {max($mx, $d)}]; set s [expr {$s + $d * $d}]; set peak [expr {max($peak, abs($x))}]
  }
  return [list $n $mx [expr {$n ? sqrt($s / $n) : 0}] $peak $first]
}
set departure 1e-6  ;# [m]: when a history is said to depart from the CTS one
# steps iterations perStep retried wall failure fallbacks abandoned training substepped, from
# the run's run_summary.tcl (written by wheelset.tcl) and its exit status.
proc summary {dir} {
  set status [expr {[file exists $dir/exit_status] ? [string trim [readFile $dir/exit_status]] : "?"}]
  if {![file exists $dir/run_summary.tcl]} {
    return [list 0 0 0 0 0 "no run summary (exit status $status)" 0 0 0 0]
  }
  set d [readFile $dir/run_summary.tcl]
  set steps [dict get $d steps]
  set failure [expr {[dict get $d failedStep] ? "step [dict get $d failedStep] did not converge" : ""}]
  if {$status ne "0" && $status ne "?"} { append failure " (exit status $status)" }
  return [list $steps [dict get $d iterations] [format %.2f [expr {double([dict get $d iterations]) / max(1, $steps)}]] \
      [dict get $d retries] [dict get $d wall] [string trim $failure] [dict get $d fallbackSteps] \
      [dict get $d abandonedIterations] [dict get $d training] [dict get $d substepped] \
      [dict get $d bpForms] [expr {[dict exists $d domainForms] ? [dict get $d domainForms] : 0}]]
}
proc readFile {path} { set f [open $path]; set t [read $f]; close $f; return $t }
proc label {v} {
  return [dict get {nodal "BPTS nodal (paper, 36 inputs)" nodal37 "BPTS nodal, 37 inputs" robust "BPTS nodal, 2 % quantile output scaling" virtual "BPTS virtual layout" exact "BPTS stiffness only, exact damping" tread "BPTS tread network (≤ 0.15 rad), exact damping" auto "auto (train in the run)"} $v]
}
set md [open $out/report.md w]
puts $md "# CTS vs BPTS: single wheelset over the seven-span bridge\n"
puts $md "Produced by `examples/wheelset/compare_cts_bpts` ([clock format [clock seconds] -format %Y-%m-%d]). Every BPTS run redoes a step with the CTS when 25 BP iterations do not converge it (`-fallback 25`), and counts it. A step that fails anyway (Newton cycling at the S1002/UIC60 contact-point jumps, with either tangent) is retried with a line search, then in 2, 4 or 8 sub-steps (counted); a step none of them converges ends the run (no tolerance is relaxed); iteration counts are those of the converged attempts (sub-steps included)."
set S(cts) [summary $out/cts]
foreach v $variants { set S($v) [summary $out/bp_$v] }
set head "| | CTS"; set sep "|---|---"
foreach v $variants { append head " | [label $v]"; append sep "|---" }
puts $md "\n$head |\n$sep|"
foreach {name idx} {"steps" 0 "Newton iterations (converged attempts)" 1 "iterations per step" 2 "steps redone with the CTS (fallback)" 6 "iterations of the abandoned BP attempts" 7 "steps retried with a line search" 3 "steps then sub-stepped (2, 4, 8)" 9 "BP tangent formations (left wheel)" 10 "CTS formations outside the network's domain (left wheel)" 11 "training in the run \[s\]" 8 "wall time \[s\]" 4} {
  set row "| $name | [lindex $S(cts) $idx]"
  foreach v $variants { append row " | [lindex $S($v) $idx]" }
  puts $md "$row |"
}
set row "| total iterations per step (incl. abandoned) | [lindex $S(cts) 2]"
foreach v $variants {
  lassign $S($v) st it - - - - - ab
  append row " | [expr {$st > 0 ? [format %.2f [expr {double($it + $ab) / $st}]] : "-"}]"
}
puts $md "$row |"
set row "| wall time per step / CTS |"
lassign $S(cts) cs - - - cw
foreach v $variants {
  lassign $S($v) bs - - - bw
  append row " | [expr {$cs > 0 && $bs > 0 ? [format %.3f [expr {($bw / $bs) / ($cw / $cs)}]] : "-"}]"
}
puts $md "$row |"
foreach v [concat cts $variants] { if {[lindex $S($v) 5] ne ""} { puts $md "\n[expr {$v eq "cts" ? "CTS" : [label $v]}]: [lindex $S($v) 5]." } }

puts $md "\n## Left-wheel histories (paper Figs. 12-13), difference from the CTS\n"
puts $md "| run | steps compared | max abs diff, lateral displacement \[m\] | RMS | peak (CTS) | first t with diff > 1 µm \[s\] | max abs diff, lateral acceleration \[m/s²\] | RMS | peak (CTS) |\n|---|---|---|---|---|---|---|---|---|"
set dc [readRows $out/cts/left_wheel_disp.out]; set ac [readRows $out/cts/left_wheel_accel.out]
foreach v $variants {
  lassign [diffStats $dc [readRows $out/bp_$v/left_wheel_disp.out] 1] n dmax drms dpeak dfirst
  lassign [diffStats $ac [readRows $out/bp_$v/left_wheel_accel.out] 1] n2 amax arms apeak
  puts $md "| [label $v] | $n | [format %.3e $dmax] | [format %.3e $drms] | [format %.3e $dpeak] | $dfirst | [format %.3e $amax] | [format %.3e $arms] | [format %.3e $apeak] |"
}

puts $md "\n## Training (Eq. 9-10)\n"
puts $md "MAPE over all samples, true values below 1e-6 of the component's maximum left out (counts in train.*.log); block error = ‖K̂ − K‖/‖K‖ of the stacked 12×18 \[∂R_w/∂u; ∂R_r/∂u\] (C likewise), median / 95th percentile. Paper MAPE: 1.14 %, 0.34 %, 0.0042 %.\n"
puts $md "| network | wheel | samples | train time \[s\] | validation MSE, K groups | C groups | MAPE dRw1/du1, dRr2/du2, dRr4/du16 | block error K | block error C |\n|---|---|---|---|---|---|---|---|---|"
foreach v $variants {
  if {![file exists $out/training.$v.txt]} { continue }
  set f [open $out/training.$v.txt]
  while {[gets $f line] >= 0} {
    lassign $line side r
    set mse [dict get $r mse]
    lassign [dict get $r blockError] k50 k95 c50 c95
    # A stiffness-only network (-outputs K) has K groups only and no C error: its damping is exact.
    set h [expr {$c50 eq "" ? [llength $mse] : [llength $mse] / 2}]
    set kmse [lrange $mse 0 [expr {$h - 1}]]; set cmse [lrange $mse $h end]
    set cm [expr {[llength $cmse] ? "[format %.2e [tcl::mathfunc::min {*}$cmse]]…[format %.2e [tcl::mathfunc::max {*}$cmse]]" : "-"}]
    set ce [expr {$c50 eq "" ? "exact" : "[format %.3f $c50] / [format %.3f $c95]"}]
    puts $md "| [label $v] | $side | [dict get $r samples] | [format %.0f [dict get $r seconds]] | [format %.2e [tcl::mathfunc::min {*}$kmse]]…[format %.2e [tcl::mathfunc::max {*}$kmse]] | $cm | [join [lmap m [dict get $r mape] {format %.3g%% $m}] {, }] | [format %.3f $k50] / [format %.3f $k95] | $ce |"
  }
  close $f
}

puts $md "\n## Unbalance norm per iteration (paper Table 4)\n"
puts $md "| t \[s\] | run | norms \[N\] |\n|---|---|---|"
foreach t {0.500 1.500 2.500} {
  foreach v [concat cts $variants] {
    set dir [expr {$v eq "cts" ? "cts" : "bp_$v"}]
    set line ""
    foreach row [readRows $out/$dir/unbalance_norms.out] { if {[lindex $row 0] eq $t} { set line [lrange $row 1 end] } }
    puts $md "| $t | [expr {$v eq "cts" ? "CTS" : [label $v]}] | [join [lmap x $line {format %.3g $x}] {, }] |"
  }
}
# Plots
if {[auto_execok gnuplot] ne ""} {
  set gp [open $out/plots.gp w]
  puts $gp "set terminal pngcairo size 1200,900 font 'Sans,11'\nset grid\nset key top left"
  puts $gp "set output '$out/histories.png'\nset multiplot layout 2,1\nset xlabel 'time \[s\]'"
  set pd "'$out/cts/left_wheel_disp.out' using 1:(\$2*1e3) with lines lw 3 lc rgb '#999999' title 'CTS'"
  set pa "'$out/cts/left_wheel_accel.out' using 1:2 with lines lw 3 lc rgb '#999999' title 'CTS'"
  foreach v $variants {
    append pd ", '$out/bp_$v/left_wheel_disp.out' using 1:(\$2*1e3) with lines lw 1 title '[label $v]'"
    append pa ", '$out/bp_$v/left_wheel_accel.out' using 1:2 with lines lw 1 title '[label $v]'"
  }
  puts $gp "set ylabel 'left wheel lateral displacement \[mm\]'\nplot $pd"
  puts $gp "set ylabel 'left wheel lateral acceleration \[m/s^2\]'\nplot $pa\nunset multiplot"
  set trained [lmap v $variants { expr {[file exists $out/predict.$v.left.txt] ? $v : [continue]} }]
  if {[llength $trained]} {
    puts $gp "set output '$out/prediction.png'\nset multiplot layout [llength $trained],3\nset xlabel 'sample (every 50th), left wheel'\nset key top left"
    foreach v $trained {
      foreach {c name} {2 dRw1/du1 4 dRr2/du2 6 dRr4/du16} {
        puts $gp "set ylabel '$name'\nset title '[label $v]'\nplot '$out/predict.$v.left.txt' using 1:$c with points pt 7 ps 0.4 title 'true (CTS)', '' using 1:[expr {$c+1}] with points pt 6 ps 0.4 title 'BP'"
      }
    }
    puts $gp "unset multiplot"
  }
  close $gp
  exec gnuplot $out/plots.gp
  puts $md "\n!\[histories\](histories.png)\n\n!\[prediction vs true\](prediction.png)"
}
close $md
