# WRI.so in OpenSees against wrisees (docs/opensees-plugin.md): the wheelset example run by both
# interpreters gives the same histories, in CTS, perturbation and BP mode; the plugin's errors
# are wrisees' texts. Run by wrisees:
#   wrisees test_plugin.tcl outDir openseesExe pluginDir
# Without an OpenSees executable it exits 77, which CTest reports as skipped.
set outDir [lindex $argv 0]
set exe [lindex $argv 1]
set pluginDir [lindex $argv 2]
if {$exe eq "" || ![file executable $exe]} {
  puts "skipped: no OpenSees executable configured (cmake -DWRISEES_OPENSEES_SRC=<tree> -DWRISEES_OPENSEES_EXE=<OpenSees>)"
  exit 77
}
if {![file exists [file join $pluginDir WRI.so]]} {
  puts "skipped: no WRI.so in $pluginDir (configure with -DWRISEES_OPENSEES_SRC)"
  exit 77
}
source [file join [file dirname [info script]] .. tcl testlib.tcl]
set root [file normalize [file join [file dirname [info script]] .. ..]]
source [file join $root examples common records.tcl]
set wheelset [file join $root examples wheelset wheelset.tcl]
set wrisees [info nameofexecutable]
set env(LD_LIBRARY_PATH) [file normalize $pluginDir][expr {[info exists env(LD_LIBRARY_PATH)] ? ":$env(LD_LIBRARY_PATH)" : ""}]
set env(OPENBLAS_NUM_THREADS) 1

proc runBoth {name args} {
  global exe wrisees wheelset outDir
  foreach {who cmd} [list opensees $exe wrisees $wrisees] {
    set dir [file join $outDir $name.$who]
    file delete -force $dir
    if {[catch {exec $cmd $wheelset {*}[lreplace $args 2 2 $dir] 2>@1} log]} {
      error "FAIL $name: $who did not finish: [string range $log end-2000 end]"
    }
    set f [open $dir.log w]; puts $f $log; close $f
  }
  return [list [file join $outDir $name.opensees] [file join $outDir $name.wrisees]]
}

# Equal histories: every column of every recorder file within rtol of the column's range.
proc compareRuns {name dirs rtol} {
  lassign $dirs a b
  foreach file {left_wheel_disp.out contact_left.out contact_right.out creepage_left.out} {
    set ra [readRows [file join $a $file]]; set rb [readRows [file join $b $file]]
    assertTrue "$name $file: same number of rows ([llength $ra] vs [llength $rb])" {[llength $ra] == [llength $rb] && [llength $ra] > 0}
    for {set c 0} {$c < [llength [lindex $ra 0]]} {incr c} {
      lassign [rangeDiff $ra $rb $c] worst range
      if {$range == 0} { set range [expr {max([lindex [columnDiff $ra $rb $c] 1], 1e-300)}] }
      assertTrue "$name $file column $c: |OpenSees - wrisees| $worst <= $rtol x range $range" {$worst <= $rtol * $range}
    }
  }
  puts "$name: histories equal within $rtol of their range"
}

# CTS, 60 steps (flange contact starts later; the 3000-step comparison is in the docs page),
# in the default layout (a window of rail segments) and system (WRIUmfPack).
compareRuns cts [runBoth cts CTS 60 DIR 0.6 [file join $outDir samples]] 1e-6
# The window moving: at -window 3 (3 or 4 segments: one behind, the contact's, the look-ahead)
# it moves each time the contact enters a new segment (every 30 steps at 20 m/s on 0.6 m
# segments), so OpenSees rebuilds its system at least 3 times in 100 steps.
set dirs [runBoth window3 CTS 100 DIR 0.6 "" "-connect window -window 3"]
compareRuns window3 $dirs 1e-6
set f [open [lindex $dirs 0].log]; set log [read $f]; close $f
assertTrue "window3: the window moved (log: [string range $log end-600 end])" \
    {[regexp {WRI 90011 spans rail segments (\d+)\.\.(\d+), window moved (\d+) times} $log -> w0 w1 moves] && $moves >= 3 && $w1 - $w0 + 1 >= 3 && $w1 - $w0 + 1 <= 4}
# Today's per-segment layout with OpenSees' own UmfPack, for comparison.
compareRuns segments [runBoth segments CTS 30 DIR 0.6 "" "-connect segments" "-opsSystem UmfPack"] 1e-6
# The window with OpenSees' UmfPack, which cannot follow a changed structure: a clear stop at
# the first move (no step solved with a wrong matrix), the committed steps recorded.
set dir [file join $outDir umfpack_window]
catch {exec $exe $wheelset CTS 60 $dir 0.6 "" "-connect window -window 3" "-opsSystem UmfPack" 2>@1} log
assertTrue "window + UmfPack: the plugin says why and what to use instead" \
    {[string match "*OpenSees' system UmfPack cannot follow a window that moves*use system WRIUmfPack*" $log]}
assertTrue "window + UmfPack: the run stops before the window would move" \
    {[regexp {wheelset \(CTS\): (\d+) steps,} $log -> doneSteps] && $doneSteps < 60 && $doneSteps > 0}
set rows [readRows [file join $dir left_wheel_disp.out]]
assertTrue "window + UmfPack: the recorders hold the $doneSteps committed steps" {[llength $rows] == $doneSteps}
# Perturbation tangent.
compareRuns perturb [runBoth perturb perturb 30 DIR] 1e-6
# BP: a small network trained here on the CTS samples (the tangent differs, the converged
# answers must not).
set train [file join $outDir train.tcl]
set f [open $train w]
foreach side {left right} {
  puts $f [list wriTrain -samples [file join $outDir samples].$side -out [file join $outDir net].$side \
      -hidden 8 -groups 12 -maxEpochs 40 -seed 1]
}
close $f
exec $wrisees $train 2>@1
compareRuns bp [runBoth bp BP 30 DIR 0.6 [file join $outDir net] "-fallback 10"] 1e-6

# OpenSees 3.8's defect with partially fixed retained nodes is named when a model has them
# (the ML95 vehicle's wheelset centres), not otherwise (the wheelset).
catch {exec $exe [file join $root examples vehicle ml95.tcl] 30 CTS 3 [file join $outDir ml95_os] 2>@1} mlLog
assertTrue "ML95 in OpenSees: the partially fixed retained nodes are named" \
    {[string match "*4 retained node(s)*fixed in some DOFs only*830100 830200 830300 830400*#1785*" $mlLog]}
set f [open [file join $outDir cts.opensees].log]; set ctsLog [read $f]; close $f
assertTrue "wheelset in OpenSees: no such warning" {[string first "retained node(s)" $ctsLog] < 0}

# An iterate leaving the window: the step fails with the reason, the window moves for the
# retry, which converges; the state 20 steps later is wrisees' (which never failed).
set esc [file join $root tests opensees window_escape.tcl]
set osEsc [exec $exe $esc $root 140 0.07 2>@1]
set wrEsc [exec $wrisees $esc $root 140 0.07 2>@1]
assertTrue "escape: OpenSees says why the step failed" {[string match "*outside this step's window of segments*moved*" $osEsc]}
assertTrue "escape: OpenSees fails the long step, then converges it" {[regexp {ESCAPE rcs -2 0 time (\S+) uz +(\S+) uy +(\S+) Q +(\S+)} $osEsc -> t1 uz1 uy1 q1]}
assertTrue "escape: wrisees converges it at once" {[regexp {ESCAPE rcs 0 time (\S+) uz (\S+) uy (\S+) Q (\S+)} $wrEsc -> t2 uz2 uy2 q2]}
foreach what {uz uy q} {
  set a [set ${what}1]; set b [set ${what}2]
  assertTrue "escape: $what after the retry and 20 steps, OpenSees $a = wrisees $b (1e-8)" {abs($a - $b) <= 1e-8 * abs($b)}
}

# system WRIUmfPack on a user's model without WRI: a frame on yielding base springs gives
# OpenSees' UmfPack history, through its low-rank updates (the springs' few equations).
set check [file join $root tests opensees system_check.tcl]
set env(WRIUMFPACK_STATS) 1
foreach sys {UmfPack WRIUmfPack} {
  set sysLog($sys) [exec $exe $check $sys [file join $outDir frame_$sys.out] 2>@1]
}
unset env(WRIUMFPACK_STATS)
set ra [readRows [file join $outDir frame_UmfPack.out]]; set rb [readRows [file join $outDir frame_WRIUmfPack.out]]
assertTrue "frame: 400 rows each" {[llength $ra] == 400 && [llength $rb] == 400}
for {set c 1} {$c < 7} {incr c} {
  lassign [rangeDiff $ra $rb $c] worst range
  assertTrue "frame column $c: |WRIUmfPack - UmfPack| $worst <= 1e-12 x range $range" {$range > 0 && $worst <= 1e-12 * $range}
}
assertTrue "frame: WRIUmfPack updated instead of refactorising ($sysLog(WRIUmfPack))" \
    {[regexp {(\d+) factorisations, (\d+) low-rank updated solves} $sysLog(WRIUmfPack) -> nf nu] && $nu > 100 && $nf < 10}
puts "frame: system WRIUmfPack = UmfPack within 1e-12 of the range ($nf factorisations, $nu updated solves)"

# The same error text from the plugin as from wrisees (one parser).
set script [file join $outDir bad_option.tcl]
set f [open $script w]
puts $f {model BasicBuilder -ndm 3 -ndf 6
node 1 0 0.75 0.43; node 10 0 0.75 0; node 11 1 0.75 0
catch {element WRI 5 1 -rail 10 11 -v 20 -side up} msg
puts "wrisees: $msg"}
close $f
set osLog [exec $exe $script 2>@1]
set wrLog [exec $wrisees $script 2>@1]
regexp {wrisees: (.*)} $wrLog -> wrMsg
assertTrue "wrisees rejects -side up" {[string match "*-side: expected left or right*" $wrMsg]}
assertTrue "OpenSees prints wrisees' message '$wrMsg' (log: $osLog)" {[string first $wrMsg $osLog] >= 0}
done
