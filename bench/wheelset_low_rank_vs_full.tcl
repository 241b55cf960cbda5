# The wheelset example (examples/wheelset/wheelset.tcl, CTS) run three times in one go — with
# the low-rank solve and condensed iterations (the default), with the low-rank solve and
# `-fullIterations` (every correction formed whole and pushed to every node, docs/fe-core.md
# §5b without §5d), and with `system SparseGeneral -fullFactor` (a KLU refactorisation of all
# equations per iteration) — printing the wall times, their ratios, the iteration counts and
# the largest difference of the recorded histories from the full run.
#
#   wrisees bench/wheelset_low_rank_vs_full.tcl ?nSteps? ?outDir?
set nSteps [expr {$argc > 0 ? [lindex $argv 0] : 3000}]
set outDir [expr {$argc > 1 ? [lindex $argv 1] : "results/low_rank_vs_full"}]
set example [file normalize [file join [file dirname [info script]] .. examples wheelset wheelset.tcl]]
set exe [info nameofexecutable]
proc runExample {dir sysOpts} {
  global exe example nSteps
  file delete -force $dir
  set t0 [clock milliseconds]
  set out [exec $exe $example CTS $nSteps $dir 0.6 "" "" $sysOpts 2>@1]
  set wall [expr {([clock milliseconds] - $t0) / 1000.0}]
  regexp {(\d+) steps, (\d+) iterations.*wall time ([0-9.]+) s} $out -> steps its transient
  return [list $wall $steps $its $transient $out]
}
proc readRows {file} {
  set f [open $file]; set rows {}
  while {[gets $f line] >= 0} { if {[string trim $line] ne ""} { lappend rows $line } }
  close $f
  return $rows
}
lassign [runExample $outDir/low_rank ""] wLow sLow iLow tLow outLow
lassign [runExample $outDir/low_rank_full_iterations -fullIterations] wIt sIt iIt tIt outIt
lassign [runExample $outDir/full -fullFactor] wFull sFull iFull tFull outFull
puts stdout "| run | steps | iterations | transient wall time (s) | whole script (s) |"
puts stdout "|---|---|---|---|---|"
puts stdout "| low-rank update, condensed iterations (default) | $sLow | $iLow | $tLow | $wLow |"
puts stdout "| low-rank update, full iterations (-fullIterations) | $sIt | $iIt | $tIt | $wIt |"
puts stdout "| full refactorisation (-fullFactor) | $sFull | $iFull | $tFull | $wFull |"
puts stdout "\ntransient time full / low-rank: [format %.1f [expr {$tFull / $tLow}]]; full iterations / condensed: [format %.2f [expr {$tIt / $tLow}]]; whole script full / low-rank: [format %.1f [expr {$wFull / $wLow}]]"
foreach line [split $outLow \n] { if {[string match "*time in element*" $line]} { puts stdout "low-rank breakdown: $line" } }
foreach line [split $outIt \n] { if {[string match "*time in element*" $line]} { puts stdout "full-iterations breakdown: $line" } }
foreach line [split $outFull \n] { if {[string match "*time in element*" $line]} { puts stdout "full breakdown: $line" } }
puts stdout "\nlow-rank (condensed) against the full refactorisation:"
puts stdout "\n| file | column | max abs value | max difference | relative |"
puts stdout "|---|---|---|---|---|"
foreach file {left_wheel_disp.out left_wheel_accel.out contact_left.out contact_right.out} {
  set a [readRows $outDir/low_rank/$file]
  set b [readRows $outDir/full/$file]
  set n [expr {min([llength $a], [llength $b])}]
  for {set c 1} {$c < [llength [lindex $a 0]]} {incr c} {
    set scale 0.0; set worst 0.0
    for {set i 0} {$i < $n} {incr i} {
      set x [lindex $a $i $c]; set y [lindex $b $i $c]
      set scale [expr {max($scale, abs($y))}]
      set worst [expr {max($worst, abs($x - $y))}]
    }
    if {$scale > 0} {
      puts stdout [format "| %s | %d | %.4e | %.3e | %.2e |" $file $c $scale $worst [expr {$worst / $scale}]]
    }
  }
}
