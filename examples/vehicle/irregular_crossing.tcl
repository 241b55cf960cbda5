# The ML95 vehicle at 30 m/s over the seven-span bridge on a German low-disturbance track sample,
# with the running-safety / comfort / deck verdict (docs/safety.md, docs/irregularity.md).
#   wrisees examples/vehicle/irregular_crossing.tcl ?outDir? ?speed? ?nSteps? ?psd? ?seed?
# defaults: results/ml95_irregular, 30 m/s, 3000 steps, germanLow, seed 1. Wavelengths 1-80 m
# (the spectrum's usual band for vehicle dynamics; the longest are far below the car body's
# frequencies at this speed), dx 0.25 m, covering the whole bridge. Newmark's extrapolated
# predictor (docs/fe-core.md §4): the same steps as OpenSees' in 2.1 instead of 7.3 Newton
# iterations per step on this track, with no line-search retries (766 with the other).
set outDir [expr {$argc > 0 ? [lindex $argv 0] : "results/ml95_irregular"}]
set speed  [expr {$argc > 1 ? [lindex $argv 1] : 30.0}]
set nSteps [expr {$argc > 2 ? [lindex $argv 2] : 3000}]
set psd    [expr {$argc > 3 ? [lindex $argv 3] : "germanLow"}]
set seed   [expr {$argc > 4 ? [lindex $argv 4] : 1}]
file mkdir $outDir
set here [file dirname [info script]]
set r [trackIrregularity -psd $psd -length 228.2 -x0 0 -dx 0.25 -lambda 1 80 -seed $seed -out $outDir/track]
puts "irregular_crossing: $psd seed $seed, RMS vertical [format %.2f [expr {1e3 * [dict get $r rmsVertical]}]] mm, alignment [format %.2f [expr {1e3 * [dict get $r rmsAlignment]}]] mm, cross-level [format %.2f [expr {1e3 * [dict get $r rmsCrossLevel]}]] mm, gauge [format %.2f [expr {1e3 * [dict get $r rmsGauge]}]] mm"
set exe [info nameofexecutable]
set log [exec $exe [file join $here ml95.tcl] $speed CTS $nSteps $outDir "-irregularity $outDir/track -predictor extrapolated" 2>@1]
set f [open $outDir/run.log w]; puts $f $log; close $f
foreach line [split $log \n] { if {[string match "ml95*" $line]} { puts $line } }
puts [exec $exe [file join $here safety_report.tcl] $outDir "ML95, [format %g $speed] m/s, $psd (seed $seed)" 2>@1]
