# Report of compare_cts_bpts (arg: outDir): history differences, MAPE, unbalance norms at
# t = 0.5, 1.5, 2.5 s, iterations and run times; PNG plots with gnuplot when available.
set out [lindex $argv 0]
proc readCols {file} {
  set rows {}
  set f [open $file]
  while {[gets $f line] >= 0} { if {[string trim $line] ne "" && [string index $line 0] ne "#"} { lappend rows $line } }
  close $f
  return $rows
}
proc diffStats {a b col} {
  set n [expr {min([llength $a], [llength $b])}]
  set mx 0.0; set s 0.0; set peak 0.0
  for {set i 0} {$i < $n} {incr i} {
    set x [lindex [lindex $a $i] $col]; set y [lindex [lindex $b $i] $col]
    set d [expr {abs($x - $y)}]
    set mx [expr {max($mx, $d)}]; set s [expr {$s + $d * $d}]; set peak [expr {max($peak, abs($x))}]
  }
  return [list $n $mx [expr {$n ? sqrt($s / $n) : 0}] $peak]
}
proc summary {log} {
  set f [open $log]; set txt [read $f]; close $f
  if {[regexp {wheelset \((\w+)\): (\d+) steps, (\d+) iterations, ([\d.]+) per step, (\d+) steps retried with a line search, wall time ([\d.]+) s( -- step \d+ did not converge)?} $txt -> mode steps its per retr wall tail]} {
    return [list $steps $its $per $retr $wall [string trim $tail " -"]]
  }
  return {0 0 0 0 0 "no summary line"}
}
set md [open $out/report.md w]
puts $md "# CTS vs BPTS: single wheelset over the seven-span bridge\n"
puts $md "Produced by `examples/wheelset/compare_cts_bpts` ([clock format [clock seconds] -format %Y-%m-%d])."
lassign [summary $out/cts.log] cs ci cp cr cw ct
lassign [summary $out/bp.log] bs bi bp br bw bt
puts $md "\n| | CTS | BPTS |\n|---|---|---|"
puts $md "| steps | $cs | $bs |"
puts $md "| Newton iterations | $ci | $bi |"
puts $md "| iterations per step | $cp | $bp |"
puts $md "| steps retried with a line search | $cr | $br |"
puts $md "| wall time \[s\] | $cw | $bw |"
set ratio [expr {$cs > 0 && $bs > 0 ? ($bw / $bs) / ($cw / $cs) : 0}]
puts $md "| wall time per step, BPTS / CTS | | [format %.3f $ratio] |"
if {$bt ne ""} { puts $md "\nBPTS run: $bt." }
if {$ct ne ""} { puts $md "\nCTS run: $ct." }
set dc [readCols $out/cts/left_wheel_disp.out]; set db [readCols $out/bp/left_wheel_disp.out]
set ac [readCols $out/cts/left_wheel_accel.out]; set ab [readCols $out/bp/left_wheel_accel.out]
lassign [diffStats $dc $db 1] n dmax drms dpeak
lassign [diffStats $ac $ab 1] n2 amax arms apeak
puts $md "\n## Left-wheel histories (paper Figs. 12-13), over the $n common steps\n"
puts $md "| | max abs difference | RMS difference | peak (CTS) |\n|---|---|---|---|"
puts $md "| lateral displacement \[m\] | [format %.3e $dmax] | [format %.3e $drms] | [format %.3e $dpeak] |"
puts $md "| lateral acceleration \[m/s²\] | [format %.3e $amax] | [format %.3e $arms] | [format %.3e $apeak] |"
puts $md "\n## Training (Eq. 9-10)\n"
set f [open $out/training.txt]
while {[gets $f line] >= 0} {
  lassign $line side r
  set mse [dict get $r mse]
  set kmse [lrange $mse 0 11]; set cmse [lrange $mse 12 end]
  puts $md "* $side wheel: [dict get $r samples] samples, [dict get $r seconds] s; validation MSE K groups [format %.2e [tcl::mathfunc::min {*}$kmse]]…[format %.2e [tcl::mathfunc::max {*}$kmse]], C groups [format %.2e [tcl::mathfunc::min {*}$cmse]]…[format %.2e [tcl::mathfunc::max {*}$cmse]]; MAPE dRw1/du1, dRr2/du2, dRr4/du16: [join [lmap m [dict get $r mape] {format %.3g%% $m}] {, }] (paper: 1.14 %, 0.34 %, 0.0042 %; near-zero true values left out, see train.log)"
}
close $f
puts $md "\n## Unbalance norm per iteration (paper Table 4)\n"
puts $md "| t \[s\] | tangent | norms \[N\] |\n|---|---|---|"
foreach t {0.500 1.500 2.500} {
  foreach {name dir} {CTS cts BPTS bp} {
    set line ""
    if {[file exists $out/$dir/unbalance_norms.out]} {
      foreach row [readCols $out/$dir/unbalance_norms.out] { if {[lindex $row 0] eq $t} { set line [lrange $row 1 end] } }
    }
    puts $md "| $t | $name | [join [lmap v $line {format %.3g $v}] {, }] |"
  }
}
# Plots
if {[auto_execok gnuplot] ne ""} {
  set gp [open $out/plots.gp w]
  puts $gp "set terminal pngcairo size 1200,800 font 'Sans,11'\nset grid"
  puts $gp "set output '$out/histories.png'\nset multiplot layout 2,1\nset xlabel 'time \[s\]'"
  puts $gp "set ylabel 'left wheel lateral displacement \[mm\]'\nplot '$out/cts/left_wheel_disp.out' using 1:(\$2*1e3) with lines lw 2 title 'CTS', '$out/bp/left_wheel_disp.out' using 1:(\$2*1e3) with lines dt 2 lw 1 title 'BPTS'"
  puts $gp "set ylabel 'left wheel lateral acceleration \[m/s^2\]'\nplot '$out/cts/left_wheel_accel.out' using 1:2 with lines lw 2 title 'CTS', '$out/bp/left_wheel_accel.out' using 1:2 with lines dt 2 lw 1 title 'BPTS'\nunset multiplot"
  puts $gp "set output '$out/prediction.png'\nset multiplot layout 1,3\nset xlabel 'sample (every 50th)'"
  foreach {c name} {2 dRw1/du1 4 dRr2/du2 6 dRr4/du16} {
    puts $gp "set ylabel '$name'\nplot '$out/predict.left.txt' using 1:$c with points pt 7 ps 0.5 title 'true (CTS)', '' using 1:[expr {$c+1}] with points pt 6 ps 0.5 title 'BP'"
  }
  puts $gp "unset multiplot"
  close $gp
  exec gnuplot $out/plots.gp
  puts $md "\n!\[histories\](histories.png)\n\n!\[prediction vs true\](prediction.png)"
}
close $md
