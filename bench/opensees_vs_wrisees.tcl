# The wheelset example (CTS) in OpenSees with WRI.so and in wrisees, one after the other in one
# script, and how far their histories are apart (docs/opensees-plugin.md §7).
#
#   build/wrisees bench/opensees_vs_wrisees.tcl openseesExe ?nSteps=300? ?outDir=results/os_vs_wrisees? ?pluginDir=build?
set exe [lindex $argv 0]
set nSteps [expr {$argc > 1 ? [lindex $argv 1] : 300}]
set outDir [expr {$argc > 2 ? [lindex $argv 2] : "results/os_vs_wrisees"}]
set pluginDir [file normalize [expr {$argc > 3 ? [lindex $argv 3] : "build"}]]
if {$exe eq "" || ![file executable $exe]} { error "opensees_vs_wrisees: give the OpenSees executable" }
if {![file exists $pluginDir/WRI.so]} { error "opensees_vs_wrisees: no WRI.so in $pluginDir" }
set here [file dirname [info script]]
source [file join $here .. examples common records.tcl]
set wheelset [file join $here .. examples wheelset wheelset.tcl]
set env(LD_LIBRARY_PATH) $pluginDir[expr {[info exists env(LD_LIBRARY_PATH)] ? ":$env(LD_LIBRARY_PATH)" : ""}]
set env(OPENBLAS_NUM_THREADS) 1
file mkdir $outDir
foreach who {wrisees OpenSees} cmd [list [info nameofexecutable] $exe] {
  set t0 [clock milliseconds]
  exec $cmd $wheelset CTS $nSteps $outDir/$who > $outDir/$who.log 2>@1
  set total($who) [expr {([clock milliseconds] - $t0) / 1000.0}]
  set f [open $outDir/$who/run_summary.tcl]; set S($who) [read $f]; close $f
}
puts "| | steps | iterations | transient wall time | per step | whole script |"
puts "|---|---|---|---|---|---|"
foreach who {wrisees OpenSees} {
  set d $S($who)
  puts [format "| %s + WRI | %d | %d | %.1f s | %.2f ms | %.1f s |" $who [dict get $d steps] [dict get $d iterations] \
      [dict get $d wall] [expr {1000.0 * [dict get $d wall] / max(1, [dict get $d steps])}] $total($who)]
}
puts [format "ratio OpenSees / wrisees per step: %.0f" [expr {[dict get $S(OpenSees) wall] / max(1e-9, [dict get $S(wrisees) wall])}]]
# Largest difference of each left-wheel history relative to its range.
foreach file {left_wheel_disp.out left_wheel_accel.out contact_left.out} {
  set a [readRows $outDir/OpenSees/$file]; set b [readRows $outDir/wrisees/$file]
  set worst 0.0
  for {set c 1} {$c < [llength [lindex $a 0]]} {incr c} {
    lassign [rangeDiff $a $b $c] d range
    if {$range > 0} { set worst [expr {max($worst, $d / $range)}] }
  }
  puts [format "%s: %d rows each, largest |OpenSees - wrisees| / range over the columns %.2e" $file [llength $a] $worst]
}
