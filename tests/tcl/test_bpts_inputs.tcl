# BPTS inputs a careless user gives (issue: hardening): a sample file on a full disk, an
# unwritable path for -tangent auto's network, a -maxContactAngle that leaves nothing, an
# absurd -hidden — each a clear error at once, naming what is wrong.
source testlib.tcl
source conical_wheelset.tcl
set tanG 0.05; set r0 0.43; set V 5.0; set dt 0.004; set Rc 0.3; set axleLoad 1.0e5; set y0 2.0e-3
# -record onto a full disk (/dev/full): the samples were lost without a word while analyze
# returned 0; now the first write fails the element command or the step with the file's name.
if {[file exists /dev/full]} {
  set rc [catch {
    buildConicalWheelset CTS 25 1e-3 60 "-record /dev/full"
    analyze 5 $dt
  } msg]
  assertTrue "-record /dev/full: an error" {$rc == 1}
  assertTrue "-record /dev/full: names the file and the cause ($msg)" {[string match "*-record*sample file '/dev/full'*No space left on device*" $msg]}
}
# -tangent auto's -bp path is checked when the element is made, not after the run and training
expectError "auto with an unwritable -bp" {
  buildConicalWheelset auto 25 1e-3 60 "-trainAfter 10 -bp /no/such/dir/net.%TAG%"
} "*element WRI 11: -bp: cannot write the trained network to '/no/such/dir/net.11'*"
# a few real samples to train on
set rec $::outDir/bpts_inputs
buildConicalWheelset CTS 25 1e-3 60 "-record $rec.%TAG%"
for {set i 0} {$i < 30} {incr i} { if {[analyze 1 $dt] != 0} { error "step $i failed" } }
wipe
expectError "-maxContactAngle below every state" {wriTrain -samples $rec.11 -out $::outDir/net_none -maxContactAngle 1e-9} \
    "*only 0 samples; at least 10 are needed (-maxContactAngle 1e-09 rad left out * of the * recorded: their patches are steeper)*"
expectError "-hidden beyond 10000" {wriTrain -samples $rec.11 -out $::outDir/net_big -hidden 1000000000} \
    "*-hidden must be from 1 to 10000*"
done
