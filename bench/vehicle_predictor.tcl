# The ML95 vehicle (examples/vehicle/ml95.tcl, CTS) run with Newmark's two predictors one after
# the other — kept (OpenSees) and extrapolated (docs/fe-core.md §4) — on the smooth track and,
# with `irregular`, on a German low-disturbance sample; prints iterations, line-search retries,
# wall times, their ratio and the largest difference of the recorded lateral histories.
#
#   wrisees bench/vehicle_predictor.tcl ?nSteps=3000? ?speed=30? ?smooth|irregular? ?outDir?
set nSteps [expr {$argc > 0 ? [lindex $argv 0] : 3000}]
set speed  [expr {$argc > 1 ? [lindex $argv 1] : 30}]
set track  [expr {$argc > 2 ? [lindex $argv 2] : "smooth"}]
set outDir [expr {$argc > 3 ? [lindex $argv 3] : "results/vehicle_predictor"}]
if {$track ni {smooth irregular}} { error "vehicle_predictor.tcl: track must be smooth or irregular, got '$track'" }
file mkdir $outDir
set example [file normalize [file join [file dirname [info script]] .. examples vehicle ml95.tcl]]
set exe [info nameofexecutable]
set extra {}
if {$track eq "irregular"} {
  trackIrregularity -psd germanLow -length 228.2 -x0 0 -dx 0.25 -lambda 1 80 -seed 1 -out $outDir/track
  set extra [list -irregularity $outDir/track]
}
proc run {predictor} {
  global exe example nSteps speed outDir extra
  set dir $outDir/$predictor
  file delete -force $dir
  set out [exec $exe $example $speed CTS $nSteps $dir [list -predictor $predictor {*}$extra] 2>@1]
  regexp {(\d+) steps, (\d+) iterations, ([0-9.]+) per step, (\d+) steps retried with a line search, (\d+) sub-stepped, wall time ([0-9.]+) s} \
      $out -> steps its per retried sub wall
  return [list $steps $its $per $retried $sub $wall]
}
proc readRows {file} {
  set f [open $file]; set rows {}
  while {[gets $f line] >= 0} { if {[string trim $line] ne ""} { lappend rows $line } }
  close $f
  return $rows
}
set k [run kept]
set x [run extrapolated]
puts "vehicle_predictor: $track track, $speed m/s, $nSteps steps"
foreach name {kept extrapolated} r [list $k $x] {
  lassign $r steps its per retried sub wall
  puts [format "  %-12s %5d steps, %6d iterations (%.2f per step), %4d line-search retries, %d sub-stepped, transient %.1f s" \
      $name $steps $its $per $retried $sub $wall]
}
puts [format "  wall time extrapolated / kept: %.3f" [expr {[lindex $x 5] / [lindex $k 5]}]]
set worst 0.0; set scale 0.0
foreach ra [readRows $outDir/kept/wheelsets_lateral.out] rb [readRows $outDir/extrapolated/wheelsets_lateral.out] {
  for {set c 1} {$c < [llength $ra]} {incr c} {
    set worst [expr {max($worst, abs([lindex $ra $c] - [lindex $rb $c]))}]
    set scale [expr {max($scale, abs([lindex $ra $c]))}]
  }
}
puts [format "  largest difference of the wheelsets' lateral displacements: %.2e m (of %.2e m)" $worst $scale]
