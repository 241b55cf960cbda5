# The worker team (docs/fe-core.md §5g): the WRI elements' state updates, their tangents and the
# capacitance leaves shared between two threads give the same records, byte for byte, as one
# thread; an element's error raised on a worker is the error of the one-thread run, in the
# elements' order, with the committed state kept.
source [file join [file dirname [info script]] testlib.tcl]
set exe [info nameofexecutable]
set here [file dirname [file normalize [info script]]]
set root [file normalize [file join $here .. ..]]

proc runWith {threads args} {
  global exe
  set saved [expr {[info exists ::env(WRISEES_THREADS)] ? $::env(WRISEES_THREADS) : ""}]
  set ::env(WRISEES_THREADS) $threads
  set rc [catch {exec $exe {*}$args 2>@1} msg]
  if {$saved eq ""} { unset ::env(WRISEES_THREADS) } else { set ::env(WRISEES_THREADS) $saved }
  return [list $rc $msg]
}
proc readFile {f} { set h [open $f]; set s [read $h]; close $h; return $s }
proc recordFiles {dir} {
  set out {}
  foreach f [lsort [glob -nocomplain -directory $dir -tails */*.out *.out]] { lappend out $f }
  return $out
}

# Two ML95 cars (16 wheels, two capacitance leaves), CTS and the perturbation tangent, and the
# ML95 vehicle with a user option (-mu 0.25): one thread against two.
foreach {name script args} [list \
    train_cts [file join $root examples vehicle train.tcl] {2 30 CTS 40 DIR} \
    train_perturb [file join $root examples vehicle train.tcl] {2 30 perturb 8 DIR} \
    ml95 [file join $root examples vehicle ml95.tcl] {30 CTS 60 DIR {-mu 0.25}}] {
  set d1 $::outDir/team_${name}_1
  set d2 $::outDir/team_${name}_2
  file delete -force $d1 $d2
  lassign [runWith 1 $script {*}[lmap a $args {expr {$a eq "DIR" ? $d1 : $a}}]] rc1 msg1
  lassign [runWith 2 $script {*}[lmap a $args {expr {$a eq "DIR" ? $d2 : $a}}]] rc2 msg2
  assertTrue "$name: runs with one thread ($msg1)" {$rc1 == 0}
  assertTrue "$name: runs with two ($msg2)" {$rc2 == 0}
  set files [recordFiles $d1]
  assertTrue "$name: records written" {[llength $files] >= 5 && $files eq [recordFiles $d2]}
  foreach f $files {
    assertTrue "$name: $f the same byte for byte" {[readFile $d1/$f] eq [readFile $d2/$f]}
  }
}

# In this process: the team takes part (two threads unless WRISEES_THREADS says otherwise) in
# the low-rank path of two wheels on elastic rails, and an error raised in the shared update is
# the first element's, as with one thread.
wipe
model BasicBuilder -ndm 3 -ndf 6
geomTransf Linear 1 0 0 1
uniaxialMaterial Elastic 1 5e7
set tagL {}; set tagR {}
for {set i 0} {$i <= 8} {incr i} {
  set x [expr {0.125 * $i}]
  node [expr {100 + $i}] $x 0.75 0.0; node [expr {200 + $i}] $x -0.75 0.0
  node [expr {300 + $i}] $x 0.75 0.0; node [expr {400 + $i}] $x -0.75 0.0
  fix [expr {100 + $i}] 1 1 0 1 1 1; fix [expr {200 + $i}] 1 1 0 1 1 1
  fix [expr {300 + $i}] 1 1 1 1 1 1; fix [expr {400 + $i}] 1 1 1 1 1 1
  element zeroLength [expr {500 + $i}] [expr {300 + $i}] [expr {100 + $i}] -mat 1 -dir 3
  element zeroLength [expr {600 + $i}] [expr {400 + $i}] [expr {200 + $i}] -mat 1 -dir 3
  lappend tagL [expr {100 + $i}]; lappend tagR [expr {200 + $i}]
  if {$i > 0} {
    element elasticBeamColumn [expr {700 + $i}] [expr {99 + $i}] [expr {100 + $i}] 7.67e-3 2.06e11 7.9e10 2.1e-6 3.04e-5 5.1e-6 1
    element elasticBeamColumn [expr {800 + $i}] [expr {199 + $i}] [expr {200 + $i}] 7.67e-3 2.06e11 7.9e10 2.1e-6 3.04e-5 5.1e-6 1
  }
}
node 10 0.5 0.75 [expr {0.43 - 2e-5}] -mass 100 100 100 1 1 1
node 11 0.5 -0.75 [expr {0.43 - 2e-5}] -mass 100 100 100 1 1 1
fix 10 1 1 0 1 1 1; fix 11 1 1 0 1 1 1
element WRI 1 10 -rail {*}$tagL -v 10 -side left -wheel conical 0.0 -railProfile circle 0.3 -cant 0 -creep none
element WRI 2 11 -rail {*}$tagR -v 10 -side right -wheel conical 0.0 -railProfile circle 0.3 -cant 0 -creep none
timeSeries Constant 1
pattern Plain 1 1 { load 10 0 0 -1000 0 0 0; load 11 0 0 -1000 0 0 0 }
constraints Transformation; system UmfPack; test NormUnbalance 1e-6 20; algorithm Newton
integrator Newmark 0.5 0.25; analysis Transient
assertTrue "two wheels within the rails" {[analyze 5 0.01] == 0}
set st [analysisStats]
assertTrue "the low-rank path" {[dict get $st lowRankFormations] > 0 && [dict get $st lowRankDeclines] == 0}
set threads [dict get $st workerThreads]
assertTrue "the team's size is reported ($threads)" {$threads >= 1}
if {![info exists ::env(WRISEES_THREADS)] && $threads > 1} {
  assertTrue "the team took part ([dict get $st teamRuns] jobs)" {[dict get $st teamRuns] > 0}
}
set u [nodeDisp 10 3]; set t [getTime]
expectError "both wheels run off: the first element's error" {analyze 1 0.01} \
    "analyze: element WRI 1: the wheel's station x = 1.1* has run past the end of its rail*"
assertClose "state kept (time)" [getTime] $t 0 0
assertClose "state kept (wheel)" [nodeDisp 10 3] $u 0 0
done
