# After a failed step the domain is back at the committed state — the WRI element's contact
# station included: it used to be updated before the time was restored, so it reported the
# contact one step ahead (issue 11). And the end of the rail is a clear error with every
# committed step recorded, not a failed step reported as a diverging iteration.
source testlib.tcl
source conical_wheelset.tcl
set tanG 0.05; set r0 0.43; set V 5.0; set Rc 0.3; set axleLoad 1.0e5; set y0 2.0e-3
buildConicalWheelset CTS 45 1e-4 20
for {set i 0} {$i < 5} {incr i} { assertTrue "step $i" {[analyze 1 0.004] == 0} }
set before [eleResponse 11 segment]
set forceBefore [eleResponse 11 contactForce]
set t [getTime]
# A test that cannot pass: the step fails and the state is reverted.
test NormUnbalance 1e-30 1
assertTrue "the step fails" {[analyze 1 0.004] < 0}
assertClose "time restored" [getTime] $t 0 1e-15
set after [eleResponse 11 segment]
assertClose "same segment" [lindex $after 0] [lindex $before 0] 0 0
assertClose "same station in the segment" [lindex $after 1] [lindex $before 1] 1e-12 1e-15
foreach a $forceBefore b [eleResponse 11 contactForce] { assertClose "same contact force" $b $a 1e-9 1e-9 }
# Running off the end: a 4 m rail, the wheel from x = 2 m at 20 m/s reaches its end at t = 0.1 s.
set V 20.0
buildConicalWheelset CTS 4 1e-4 20
recorder Node -file $::outDir/end_of_rail.out -time -node 100 -dof 2 disp
expectError "end of the rail" {analyze 200 0.004} "*element WRI 11: the wheel's station x = 4.08* has run past the end of its rail*"
assertClose "the last committed time is the end of the rail" [getTime] 0.1 1e-9
set f [open $::outDir/end_of_rail.out]; set lines [split [string trim [read $f]] \n]; close $f
assertTrue "every committed step recorded ([llength $lines])" {[llength $lines] == 25}
done
