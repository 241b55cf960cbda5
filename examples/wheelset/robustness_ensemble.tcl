# The robustness ensemble of docs/results/contact-robustness.md: the wheelset example (CTS,
# 0.1 N, plain Newton with the counted line-search / sub-step retries, no relaxed tolerance)
# for misalignments 1 mm + k 10 nm (k = 0..9), 0.5, 2, 3 and 5 mm, and friction 0.25 and 0.35.
# A run that stops early is a failure of the kernel's continuity, not bad luck.
#
#   wrisees examples/wheelset/robustness_ensemble.tcl ?nSteps? ?outDir?
#
# Writes outDir/ensemble.md (one table row per run) and prints it; exits 1 if any run stopped.
set nSteps [expr {$argc > 0 ? [lindex $argv 0] : 3000}]
set outDir [expr {$argc > 1 ? [lindex $argv 1] : "results/ensemble"}]
if {![string is integer -strict $nSteps] || $nSteps < 1} {
  error "robustness_ensemble: nSteps must be a positive integer, got '$nSteps'"
}
file mkdir $outDir
set exe [info nameofexecutable]
set example [file join [file dirname [file normalize [info script]]] wheelset.tcl]

set runs {}
for {set k 0} {$k < 10} {incr k} {
  lappend runs [list "misalignment 1 mm + ${k}0 nm" [expr {1.0e-3 + $k * 1.0e-8}] ""]
}
foreach m {0.5 2 3 5} { lappend runs [list "misalignment $m mm" [expr {$m * 1e-3}] ""] }
foreach mu {0.25 0.35} { lappend runs [list "friction $mu" 1.0e-3 "-mu $mu"] }

set rows {}
set stopped 0
foreach r $runs {
  lassign $r label mis options
  set dir [file join $outDir run[llength $rows]]
  file delete -force $dir
  if {[catch {exec $exe $example CTS $nSteps $dir 0.6 "" $options "" $mis 2>@1} out]} {
    set out "$out\n(exited with an error)"
  }
  set steps 0; set perStep "-"; set retried "-"; set sub "-"; set wall "-"; set note ""
  foreach line [split $out \n] {
    if {[regexp {^wheelset \(CTS\): (\d+) steps, (\d+) iterations, ([0-9.]+) per step, (\d+) steps retried with a line search, wall time ([0-9.]+) s(.*)$} \
             $line -> steps iters perStep retried wall tail]} {
      set note [string trim [string trimleft $tail " -"]]
    }
    regexp {^wheelset: steps sub-stepped (\d+)} $line -> sub
  }
  if {$steps < $nSteps} {
    incr stopped
    if {$note eq ""} { set note "stopped: [lindex [split [string trim $out] \n] end]" }
  }
  set row "| $label | $steps / $nSteps | $perStep | $retried | $sub | $wall | $note |"
  puts $row
  flush stdout
  lappend rows $row
}
set f [open [file join $outDir ensemble.md] w]
puts $f "| run | steps | iterations per step | line-search retries | sub-stepped | wall time \[s\] | note |"
puts $f "|---|---|---|---|---|---|---|"
foreach row $rows { puts $f $row }
close $f
puts "robustness_ensemble: [expr {[llength $runs] - $stopped}] of [llength $runs] runs completed $nSteps steps"
if {$stopped} { exit 1 }
