# The examples' transient loop: Newton as in the paper, and for a step where Newton does not
# converge, a retry with a line search, then 2, 4 and 8 sub-steps. A step that none of these
# converges ends the run: no tolerance is relaxed to get past it (docs/wri-element.md).
#
# runTransient nSteps dt normsFile label wriTags ?retry? ?algorithm? -> dict done iters retries substepped failed wall
#   retry substep skips the line search (OpenSees' line searches differ from wrisees' after
#   their first trial, docs/opensees-plugin.md §7: pure Newton gives the same iterates in both)
#   algorithm  the run's own (default Newton; a list: the command's words, e.g. {ModifiedNewton
#   -reformRatio 0.1}), set again after a line-search retry (until
#   2026-12-25 the retry left every run on Newton, whatever the script had chosen)
#   normsFile gets one line per step: time and the unbalance norm of every iteration (the last
#   try's for a retried step); recorders write sub-step times too. At a failure the WRI
#   elements' patches, forces and contact points are printed.
# The last step's norms: OpenSees' testNorms pads them with zeros to the test's maximum
# iteration count, wrisees' stops at the last iteration; testIter counts them in both.
proc stepNorms {} { lrange [testNorms] 0 [expr {[testIter] - 1}] }

# Sub-steps of h up to target. The last one is h itself when what remains differs from h by
# round-off only (0.732 − 0.7315 is 0.0005 − 5.5e-17): another Δt changes Newmark's coefficients,
# and a low-rank run then factorises the linear part and solves its cached columns again for it
# (docs/fe-core.md §5b) — for nothing, as the step after returns to the full Δt.
proc runTransientReach {target h} {
  upvar 1 iters iters
  while {[getTime] < $target - 1e-9} {
    set step [expr {$target - [getTime]}]
    if {$step > $h || abs($step - $h) <= 1e-9 * $h} { set step $h }
    if {[analyze 1 $step] != 0} { return -1 }
    incr iters [testIter]
  }
  return 0
}

# The words of `algorithm` for a run's options -predictor, -algorithm, -reformRatio and
# -tolerance (examples/vehicle/ml95.tcl, train.tcl), after checking them; a bad one goes to
# failProc (the script's own error command) naming the option and what was expected.
proc transientAlgorithm {failProc predictor algorithm reformRatio tolerance} {
  if {$predictor ni {kept extrapolated averaged}} { $failProc "-predictor must be kept, extrapolated or averaged, got '$predictor'" }
  if {$algorithm ni {Newton ModifiedNewton}} { $failProc "-algorithm must be Newton or ModifiedNewton, got '$algorithm'" }
  if {![isFiniteNumber $tolerance] || $tolerance <= 0} { $failProc "-tolerance must be a positive number of N, got '$tolerance'" }
  if {![isFiniteNumber $reformRatio] || $reformRatio < 0 || $reformRatio >= 1} { $failProc "-reformRatio must be a ratio in \[0, 1) (0: off), got '$reformRatio'" }
  if {$reformRatio > 0 && $algorithm ne "ModifiedNewton"} { $failProc "-reformRatio is ModifiedNewton's (give -algorithm ModifiedNewton)" }
  return [expr {$reformRatio > 0 ? [list ModifiedNewton -reformRatio $reformRatio] : [list $algorithm]}]
}

proc runTransient {nSteps dt normsFile label wriTags {retry linesearch} {algorithm Newton}} {
  if {$retry ni {linesearch substep}} { error "runTransient: retry must be linesearch or substep, got '$retry'" }
  if {[lindex $algorithm 0] ni {Newton ModifiedNewton}} { error "runTransient: algorithm must be Newton or ModifiedNewton (with its options), got '$algorithm'" }
  set fn [open $normsFile w]
  set iters 0; set failed 0; set retries 0; set substepped 0
  set t0 [clock milliseconds]
  # progress is wrisees' (docs/commands.md); the same driver runs in OpenSees without it.
  set showProgress [expr {[info commands progress] ne ""}]
  if {$showProgress} { progress -total $nSteps -label $label }
  for {set i 1} {$i <= $nSteps} {incr i} {
    set target [expr {$i * $dt}]
    if {[analyze 1 $dt] == 0} {
      set n [stepNorms]
      incr iters [llength $n]
      puts $fn "[format %.3f [getTime]] $n"
      continue
    }
    set rc -1
    if {$retry eq "linesearch"} {
      incr retries
      algorithm NewtonLineSearch
      set rc [analyze 1 $dt]
      algorithm {*}$algorithm
    }
    if {$rc == 0} {
      set n [stepNorms]
      incr iters [llength $n]
      puts $fn "[format %.3f [getTime]] $n"
      continue
    }
    incr substepped
    foreach k {2 4 8} {
      if {[set rc [runTransientReach $target [expr {$dt / $k}]]] == 0} { break }
    }
    if {$rc != 0} {
      set failed $i
      foreach e $wriTags {
        puts "$label: at the failure, WRI $e: patches [eleResponse $e patches], contactForce [eleResponse $e contactForce], contactPoint [eleResponse $e contactPoint]"
      }
      break
    }
    puts $fn "[format %.3f [getTime]] [stepNorms]"
  }
  close $fn
  if {$showProgress} { progress off }
  set wall [expr {([clock milliseconds] - $t0) / 1000.0}]
  set done [expr {$failed ? $failed - 1 : $nSteps}]
  return [dict create done $done iters $iters retries $retries substepped $substepped \
      failed $failed wall $wall]
}
