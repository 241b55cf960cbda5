# One row of the EN 1991-2 study (examples/study/en1991_2/run_one.tcl, docs/study.md): HSLM-A1
# over the seven-span bridge at its first resonance v = f0·D (f0 6.01 Hz, D 18 m: 390 km/h) and
# off it; the result written whole (through outDir.tmp, with `done`) or not at all.
source testlib.tcl
set script [file normalize ../../examples/study/en1991_2/run_one.tcl]
set exe [info nameofexecutable]
proc runOne {args} {
  global exe script
  return [catch {exec $exe $script {*}$args 2>@1} msg]
}
proc result {dir} { set f [open $dir/result.tcl]; set d [string trim [read $f]]; close $f; return $d }
foreach s {300 390} { file delete -force $::outDir/row_$s; runOne HSLM-A1 $s $::outDir/row_$s 0.2 }
foreach s {300 390} {
  assertTrue "row $s km/h: done" {[file exists $::outDir/row_$s/done]}
  assertTrue "row $s km/h: no temporary folder left" {![file exists $::outDir/row_$s.tmp]}
}
set off [result $::outDir/row_300]; set res [result $::outDir/row_390]
assertClose "seven spans" [llength [dict get $res peakAccel]] 7 0 0
assertClose "the filter's cut: max(30 Hz, 1.5 f0, f3)" [dict get $res fcut] 30.0 1e-12
set aRes [tcl::mathfunc::max {*}[dict get $res peakAccel]]
set aOff [tcl::mathfunc::max {*}[dict get $off peakAccel]]
puts "HSLM-A1: peak deck acceleration [format %.3f $aRes] m/s² at 390 km/h (resonance), [format %.3f $aOff] at 300"
assertTrue "resonance at f0 D: the peak far above the one off it" {$aRes > 5 * $aOff}
assertTrue "the deflection grows too" {[tcl::mathfunc::max {*}[dict get $res peakDisp]] > 2 * [tcl::mathfunc::max {*}[dict get $off peakDisp]]}
# bad input: an error naming it, and no folder left behind
file delete -force $::outDir/row_bad
assertTrue "unknown train: an error" {[runOne ICE9 300 $::outDir/row_bad] == 1}
assertTrue "unknown train: nothing written" {![file exists $::outDir/row_bad] && ![file exists $::outDir/row_bad.tmp]}
assertTrue "speed 0: an error" {[runOne HSLM-A1 0 $::outDir/row_bad] == 1}
assertTrue "speed NaN: an error" {[runOne HSLM-A1 NaN $::outDir/row_bad] == 1}
done
