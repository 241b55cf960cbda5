# After a failed step the domain is back at the committed state — the WRI element's contact
# station included: it used to be updated before the time was restored, so it reported the
# contact one step ahead (issue 11).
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
done
