# The wheelset example's options argument reaches both WRI elements and may replace the
# example's own friction coefficient: "-mu 0.25" runs (the element refuses an option given
# twice, which stopped the robustness ensemble's friction runs, examples/wheelset/
# robustness_ensemble.tcl), changes the creep forces, and "-mu 0.3" is the default bit for bit.
source testlib.tcl
set example [file normalize [file join [pwd] .. .. examples wheelset wheelset.tcl]]
set exe [info nameofexecutable]
set nSteps 20
proc runMu {name options} {
  global exe example nSteps
  set dir $::outDir/ws_options_$name
  file delete -force $dir
  set out [exec $exe $example CTS $nSteps $dir 0.6 "" $options "" 2>@1]
  assertTrue "$name: the run completes" {[regexp "wheelset \\(CTS\\): $nSteps steps" $out]}
  return [readRows $dir/contact_left.out]
}
set default [runMu default ""]
set same [runMu mu03 "-mu 0.3"]
set low [runMu mu025 "-mu 0.25"]
assertTrue "-mu 0.3 is the default" {$same eq $default}
assertTrue "same number of records" {[llength $low] == [llength $default] && [llength $low] >= $nSteps}
# contactForce: N, Fx, Fy, Mz of each patch; a lower friction changes the creep forces (columns 2, 3)
set changed 0
foreach a $default b $low {
  if {[lindex $a 2] != [lindex $b 2] || [lindex $a 3] != [lindex $b 3]} { incr changed }
}
assertTrue "-mu 0.25 changes the creep forces ($changed of [llength $low] rows)" {$changed >= $nSteps / 2}
expectError "a -mu without its value names it" {exec $exe $example CTS 2 $::outDir/ws_options_bad 0.6 "" "-mu" "" 2>@1} "*-mu*"
done
