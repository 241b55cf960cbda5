# WRI.so's speed in OpenSees, side by side in one run (docs/opensees-plugin.md §4): the same
# OpenSees build on the seven-span bridge without WRI (moving loads), the wheelset in the
# window layout with system WRIUmfPack and in the per-segment layout with OpenSees' UmfPack,
# wrisees on the same wheelset, and the ML95 vehicle (8 WRI elements) in both interpreters.
#
#   build/wrisees bench/opensees_plugin_speed.tcl openseesExe ?nSteps=300? ?outDir=results/os_speed?
#                 ?pluginDir=build? ?parts="bridge window segments wrisees ml95"?
#
# parts may also hold "systems": the wheelset for 3 steps in every layout x system pairing
# (SuperLU and the band solver take seconds per iteration on this model: 3 steps each).
set exe [lindex $argv 0]
set nSteps [expr {$argc > 1 ? [lindex $argv 1] : 300}]
set outDir [expr {$argc > 2 ? [lindex $argv 2] : "results/os_speed"}]
set pluginDir [file normalize [expr {$argc > 3 ? [lindex $argv 3] : "build"}]]
set parts [expr {$argc > 4 ? [lindex $argv 4] : "bridge window segments wrisees ml95"}]
if {$exe eq "" || ![file executable $exe]} { error "opensees_plugin_speed: give the OpenSees executable" }
foreach so {WRI.so WRIUmfPack.so} {
  if {![file exists $pluginDir/$so]} { error "opensees_plugin_speed: no $so in $pluginDir" }
}
set here [file dirname [info script]]
source [file join $here .. examples common records.tcl]
set ex [file join $here .. examples]
set env(LD_LIBRARY_PATH) $pluginDir[expr {[info exists env(LD_LIBRARY_PATH)] ? ":$env(LD_LIBRARY_PATH)" : ""}]
set env(OPENBLAS_NUM_THREADS) 1
file mkdir $outDir

proc summary {dir} { set f [open $dir/run_summary.tcl]; set d [read $f]; close $f; return $d }
proc row {what steps iters wall} {
  puts [format "| %s | %d | %.2f | %.1f s | %.1f ms |" $what $steps [expr {double($iters) / max(1, $steps)}] \
      $wall [expr {1000.0 * $wall / max(1, $steps)}]]
  flush stdout
}
# the largest difference of each column of file in a and b, relative to the column's range
proc worstDiff {a b file} {
  set ra [readRows $a/$file]; set rb [readRows $b/$file]
  set worst 0.0
  for {set c 1} {$c < [llength [lindex $ra 0]]} {incr c} {
    lassign [rangeDiff $ra $rb $c] d range
    if {$range > 0} { set worst [expr {max($worst, $d / $range)}] }
  }
  return $worst
}
proc wheelset {who dir wri sys {steps ""}} {
  global exe ex nSteps
  if {$steps eq ""} { set steps $nSteps }
  set cmd [expr {$who eq "OpenSees" ? $exe : [info nameofexecutable]}]
  set sysOpts [expr {$who eq "OpenSees" ? [list -opsSystem $sys] : ""}]
  exec $cmd $ex/wheelset/wheelset.tcl CTS $steps $dir 0.6 "" $wri $sysOpts > $dir.log 2>@1
  return [summary $dir]
}

puts "| run | steps | iterations per step | transient wall time | per step |"
puts "|---|---|---|---|---|"
if {"bridge" in $parts} {
  # the seven-span moving load of four axles, no WRI: the OpenSees build's own cost per step
  set log [exec $exe $ex/bridge/seven_span.tcl $nSteps 0.6 $outDir/bridge 2>@1]
  regexp {analyze (\d+) steps \(Newton\) returned 0 in ([0-9.]+) s} $log -> s wall
  row "OpenSees, seven-span moving load (no WRI), system UmfPack" $s $s $wall
  set bridgeMs [expr {1000.0 * $wall / $s}]
}
foreach part {window segments wrisees} {
  if {$part ni $parts} continue
  switch $part {
    window   { set d [wheelset OpenSees $outDir/wheelset_window "" WRIUmfPack]; set what "OpenSees + WRI.so, wheelset, -connect window, system WRIUmfPack" }
    segments { set d [wheelset OpenSees $outDir/wheelset_segments "-connect segments" UmfPack]; set what "OpenSees + WRI.so, wheelset, -connect segments, system UmfPack" }
    wrisees  { set d [wheelset wrisees $outDir/wheelset_wrisees "" ""]; set what "wrisees, wheelset" }
  }
  row $what [dict get $d steps] [dict get $d iterations] [dict get $d wall]
  set ms($part) [expr {1000.0 * [dict get $d wall] / max(1, [dict get $d steps])}]
}
if {"ml95" in $parts} {
  foreach who {OpenSees wrisees} cmd [list $exe [info nameofexecutable]] {
    # a run that stops (ml95.tcl exits 2 on a step it cannot converge) is reported, not fatal
    catch {exec $cmd $ex/vehicle/ml95.tcl 30 CTS $nSteps $outDir/ml95_$who > $outDir/ml95_$who.log 2>@1}
    set d [summary $outDir/ml95_$who]
    set stop [expr {[dict get $d failedStep] ? ", stopped: step [dict get $d failedStep] did not converge" : ""}]
    row "$who[expr {$who eq "OpenSees" ? " + WRI.so, -connect window, system WRIUmfPack" : ""}], ML95 vehicle (8 WRI)$stop" \
        [dict get $d steps] [dict get $d iterations] [dict get $d wall]
  }
}
if {[info exists bridgeMs] && [info exists ms(window)]} {
  puts [format "wheelset in OpenSees per step / the bridge alone in OpenSees per step: window + WRIUmfPack %.1f" [expr {$ms(window) / $bridgeMs}]]
  if {[info exists ms(segments)]} { puts [format "  segments + UmfPack %.1f" [expr {$ms(segments) / $bridgeMs}]] }
}
foreach part {window segments} {
  if {$part ni $parts || "wrisees" ni $parts} continue
  foreach file {left_wheel_disp.out contact_left.out creepage_left.out} {
    puts [format "wheelset %s vs wrisees, %s: largest |difference| / range %.2e" $part $file \
        [worstDiff $outDir/wheelset_$part $outDir/wheelset_wrisees $file]]
  }
}
if {"ml95" in $parts} {
  foreach file {wheelset1_left_disp.out car_disp.out} {
    puts [format "ML95 OpenSees vs wrisees, %s: largest |difference| / range %.2e (OpenSees 3.8's partially fixed retained nodes: docs/commands.md)" \
        $file [worstDiff $outDir/ml95_OpenSees $outDir/ml95_wrisees $file]]
  }
}
if {"systems" in $parts} {
  puts "\n| layout | system | per iteration (3 steps) | note |\n|---|---|---|---|"
  foreach {wri sys} {"" WRIUmfPack "-connect segments" WRIUmfPack "-connect segments" UmfPack
                     "" SparseGEN "" BandGeneral "-connect all" UmfPack} {
    set tag [string map {" " "" - ""} "$wri$sys"]
    if {[catch {wheelset OpenSees $outDir/sys_$tag $wri $sys 3} d]} { puts "| $wri | $sys | failed | $d |"; continue }
    puts [format "| %s | %s | %.0f ms | %d iterations |" [expr {$wri eq "" ? "-connect window" : $wri}] $sys \
        [expr {1000.0 * [dict get $d wall] / max(1, [dict get $d iterations])}] [dict get $d iterations]]
    flush stdout
  }
}
