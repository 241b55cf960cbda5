# Child of test_recorder_durability.tcl: a 1-DOF transient that records every step and prints
# the number of each committed step, until it is killed.
model BasicBuilder -ndm 1 -ndf 1
node 1 0; node 2 1 -mass 1.0; fix 1 1
uniaxialMaterial Elastic 1 1000.0
element zeroLength 1 1 2 -mat 1 -dir 1
timeSeries Linear 1
pattern Plain 1 1 { load 2 1.0 }
recorder Node -file [lindex $argv 0] -time -precision 16 -node 2 -dof 1 disp
constraints Plain; numberer Plain; system FullGeneral; test NormUnbalance 1e-9 10; algorithm Newton
integrator Newmark 0.5 0.25; analysis Transient
for {set i 1} {$i <= 1000000} {incr i} { analyze 1 0.001; puts stdout $i; flush stdout }
