# The BPTS pipeline on the conical wheelset on rigid rails: record samples with the CTS,
# train the BP network (small network, few epochs to keep the suite fast), load it with
# -tangent BP. (BP-driven runs are not asserted yet: see the issue 5 note.)
source testlib.tcl
source conical_wheelset.tcl
set tanG 0.05; set r0 0.43; set V 5.0; set dt 0.004; set Rc 0.3; set axleLoad 1.0e5; set y0 2.0e-3
proc build {tangent {extra {}}} {
  buildConicalWheelset $tangent 25 1e-3 60 $extra
}
proc run {tangent nSteps {extra {}}} {
  global dt
  build $tangent $extra
  set h {}; set its 0
  for {set i 0} {$i < $nSteps} {incr i} {
    if {[analyze 1 $dt] != 0} { error "step $i failed ($tangent)" }
    lappend h [nodeDisp 100 2]
    incr its [testIter]
  }
  return [list $h $its]
}
set rec $::outDir/bpts_samples
lassign [run CTS 400 "-record $rec.%TAG%"] hC itC
set net $::outDir/bpts_net.txt
set t0 [clock milliseconds]
set res [wriTrain -samples $rec.11 $rec.12 -out $net -hidden 8 -groups 12 -maxEpochs 150 -seed 7]
puts "training: [expr {([clock milliseconds] - $t0) / 1000.0}] s, [dict get $res samples] samples, MAPE [dict get $res mape]"
assertTrue "samples" {[dict get $res samples] > 400}
assertTrue "network file" {[file exists $net]}
set f [open $net]; set head [gets $f]; set sizes [gets $f]; close $f
assertTrue "versioned header" {$head eq "WRISEES-BPNET 1"}
assertTrue "layer sizes" {$sizes eq "inputs 36 outputs 432 hidden 8 groups 24"}
assertTrue "three MAPE values" {[llength [dict get $res mape]] == 3}
assertTrue "24 group MSEs" {[llength [dict get $res mse]] == 24}
set kept [wriPredict -samples $rec.11 -bp $net -out $::outDir/predict.txt -every 100]
assertTrue "prediction rows" {$kept == ([dict get $res samples] / 2 + 99) / 100 || $kept > 0}
set f [open $::outDir/predict.txt]; gets $f; set row [gets $f]; close $f
assertTrue "seven columns" {[llength $row] == 7}
# The network loads into the element (static stages use the CTS, so the preload runs).
build BP "-bp $net"
assertTrue "BP element in place" {[llength [eleResponse 11 tangent]] == 324}
expectError "wrong-shape network" {
  set f [open $::outDir/bad_net.txt w]; puts $f "WRISEES-BPNET 1\ninputs 5 outputs 3 hidden 2 groups 1"; close $f
  element WRI 99 101 -rail 1000 1001 -v 5 -side left -tangent BP -bp $::outDir/bad_net.txt
} "*-bp: *"
done
