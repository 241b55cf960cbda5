# A step long enough to carry the contact out of WRI.so's window of rail segments
# (docs/opensees-plugin.md §4): OpenSees fails that step with the reason, the element moves its
# window on the revert, and the script's retry converges; wrisees (no window) converges at once.
# The states after 20 more steps must agree.   OpenSees|wrisees window_escape.tcl root nSmall bigDt
set root [lindex $argv 0]
source [file join $root examples bridge seven_span_model.tcl]
source [file join $root examples wheelset wheelset_parts.tcl]
buildSevenSpan 0.6 1 10.0
geomTransf Linear 90 0 0 1
timeSeries Linear 1
pattern Plain 1 1 { addWheelset 0 2.0 {-connect window} }
pattern Plain 2 1 { sp 100 2 1.0e-3; sp 100 5 0.0; sp 100 6 0.0 }
constraints Transformation; numberer RCM; system UmfPack
test NormUnbalance 0.1 30; algorithm Newton; integrator LoadControl 0.1
analysis Static
if {[analyze 10] != 0} { error "static failed" }
loadConst -time 0.0
remove loadPattern 2
wipeAnalysis
set inOpenSees [expr {[info commands analysisStats] eq ""}]
constraints Transformation; numberer RCM
if {$inOpenSees} { system WRIUmfPack } else { system SparseGeneral }
test NormUnbalance 0.1 30; algorithm Newton; integrator Newmark 0.5 0.25
analysis Transient
set log {}
set nSmall [lindex $argv 1]; set big [lindex $argv 2]
for {set i 0} {$i < $nSmall} {incr i} { if {[analyze 1 0.001] != 0} { error "small step $i failed" } }
set rc [analyze 1 $big]
lappend log $rc
if {$rc != 0} { set rc [analyze 1 $big]; lappend log $rc }
for {set i 0} {$i < 20} {incr i} { if {[analyze 1 0.001] != 0} { error "small step after $i failed" } }
puts "ESCAPE rcs $log time [getTime] uz [nodeDisp 101 3] uy [nodeDisp 101 2] Q [lindex [eleResponse 90011 contactForce] 0]"
