# The study's envelope and verdict (docs/study.md) from the rows of manifest.tsv.
#   wrisees aggregate.tcl outDir ?--allow-incomplete?
# Refuses (exit 3) when a row has no `done`, unless --allow-incomplete: then every verdict of
# the table says INCOMPLETE and the missing rows are listed.
set out [lindex $argv 0]
set allow [expr {[lindex $argv 1] eq "--allow-incomplete"}]
if {![file isfile $out/manifest.tsv]} { error "aggregate: no manifest.tsv in '$out'" }
set f [open $out/manifest.tsv]; set lines [lrange [split [string trim [read $f]] \n] 1 end]; close $f
set missing {}; set envl {}
foreach line $lines {
  lassign [split $line \t] row train speed dir
  if {![file exists $out/$dir/done]} { lappend missing "$row ($train at $speed km/h)"; continue }
  set fr [open $out/$dir/result.tcl]; set r [string trim [read $fr]]; close $fr
  set a [tcl::mathfunc::max {*}[dict get $r peakAccel]]
  set u [tcl::mathfunc::max {*}[dict get $r peakDisp]]
  dict set envl $speed $train [list $a $u]
  set f0 [dict get $r f0]
}
set incomplete [expr {[llength $missing] > 0}]
if {$incomplete && !$allow} {
  puts stderr "aggregate: [llength $missing] of [llength $lines] rows have no result: [join [lrange $missing 0 9] {, }][expr {[llength $missing] > 10 ? ", ..." : ""}]; no verdict over an incomplete sweep (re-run the study to complete it, or --allow-incomplete)"
  exit 3
}
# the envelope over trains, per speed; the governing row
set best {0 {} {}}; set bestU {0 {} {}}
set tsv [open $out/envelope.tsv w]
puts $tsv "speedKmh\tpeakAccel\ttrain\tpeakDisp\ttrainDisp"
foreach speed [lsort -real [dict keys $envl]] {
  set am 0; set at {}; set um 0; set ut {}
  dict for {t v} [dict get $envl $speed] {
    lassign $v a u
    if {$a > $am} { set am $a; set at $t }
    if {$u > $um} { set um $u; set ut $t }
  }
  puts $tsv "$speed\t$am\t$at\t$um\t$ut"
  if {$am > [lindex $best 0]} { set best [list $am $at $speed] }
  if {$um > [lindex $bestU 0]} { set bestU [list $um $ut $speed] }
}
close $tsv
# resonance speeds v_i = f0 D / i of the HSLM trains in the sweep (Table E.1's D)
array set D {HSLM-A1 18 HSLM-A2 19 HSLM-A3 20 HSLM-A4 21 HSLM-A5 22 HSLM-A6 23 HSLM-A7 24 HSLM-A8 25 HSLM-A9 26 HSLM-A10 27}
set res {}
foreach t [lsort -unique [lmap l $lines {lindex [split $l \t] 1}]] {
  if {[info exists D($t)] && [info exists f0]} {
    set r {}
    foreach i {1 2 3 4} { lappend r [format %.0f [expr {3.6 * $f0 * $D($t) / $i}]] }
    lappend res "$t: [join $r {, }] km/h"
  }
}
proc verdict {ok} {
  global incomplete
  if {$incomplete} { return "**INCOMPLETE**" }
  return [expr {$ok ? "pass" : "**FAIL**"}]
}
set md [open $out/envelope.md w]
puts $md "# EN 1991-2 dynamic study: the seven-span bridge\n"
if {$incomplete} { puts $md "**INCOMPLETE SWEEP — no verdict.** [llength $missing] of [llength $lines] rows have no result: [join $missing {, }].\n" }
puts $md "[llength $lines] rows ([llength [dict keys $envl]] speeds evaluated), trains as moving loads (docs/study.md: damping, filter, what is simplified). First bending frequency f0 = [expr {[info exists f0] ? [format %.3f $f0] : "?"}] Hz. Resonance speeds f0·D/i (i = 1 … 4): [join $res {; }].\n"
puts $md "| quantity | limit | value | margin | governing train, speed | verdict |\n|---|---|---|---|---|---|"
lassign $best a t v
foreach {name lim} {"peak deck acceleration, ballasted track" 3.5 "peak deck acceleration, direct fastening" 5.0} {
  puts $md "| $name (≤ 30 Hz) | $lim m/s² | [format %.3f $a] m/s² | [format %+.3f [expr {$lim - $a}]] m/s² | $t, $v km/h | [verdict [expr {$a <= $lim}]] |"
}
lassign $bestU u t v
puts $md "| peak mid-span deflection | (not checked here) | [format %.3f [expr {1e3 * $u}]] mm | — | $t, $v km/h | — |"
puts $md "\nEnvelope per speed: envelope.tsv (speed, peak acceleration and its train, peak deflection and its train)."
if {[auto_execok gnuplot] ne ""} {
  set gp [open $out/envelope.gp w]
  puts $gp "set terminal pngcairo size 1000,600\nset output '$out/envelope.png'\nset grid\nset xlabel 'speed \[km/h\]'\nset ylabel 'peak deck acceleration \[m/s^2\]'"
  puts $gp "plot '$out/envelope.tsv' every ::1 using 1:2 with linespoints title 'envelope over trains', 3.5 title 'ballasted 3.5', 5.0 title 'direct fastening 5.0'"
  close $gp
  exec gnuplot $out/envelope.gp
  puts $md "\n!\[envelope\](envelope.png)"
}
close $md
puts "aggregate: $out/envelope.md — peak deck acceleration [format %.3f $a] m/s² ([lindex $best 1], [lindex $best 2] km/h)[expr {$incomplete ? ", INCOMPLETE" : ""}]"
if {$incomplete} { exit 3 }
