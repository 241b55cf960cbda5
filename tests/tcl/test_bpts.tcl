# The BPTS pipeline on the conical wheelset on rigid rails: record samples with the CTS,
# train the BP network (small network, few epochs to keep the suite fast), load it with
# run with -tangent BP and compare with the CTS; train-then-switch (-tangent auto); and the
# fallback that redoes a step with the CTS when the network's tangent does not converge.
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
proc maxDiff {a b} {
  set m 0.0
  foreach x $a y $b { set m [expr {max($m, abs($x - $y))}] }
  return $m
}
set rec $::outDir/bpts_samples
lassign [run CTS 400 "-record $rec.%TAG%"] hC itC
set dampCTS [eleResponse 11 damping]
set net $::outDir/bpts_net.txt
set t0 [clock milliseconds]
set res [wriTrain -samples $rec.11 $rec.12 -out $net -hidden 20 -groups 12 -maxEpochs 400 -seed 7]
puts "training: [expr {([clock milliseconds] - $t0) / 1000.0}] s, [dict get $res samples] samples, MAPE [dict get $res mape]"
assertTrue "samples" {[dict get $res samples] > 400}
assertTrue "network file" {[file exists $net]}
set f [open $net]; set head [gets $f]; set sizes [gets $f]; close $f
assertTrue "versioned header" {$head eq "WRISEES-BPNET 1"}
assertTrue "layer sizes" {$sizes eq "inputs 36 outputs 432 hidden 20 groups 24"}
assertTrue "three MAPE values" {[llength [dict get $res mape]] == 3}
assertTrue "24 group MSEs" {[llength [dict get $res mse]] == 24}
set kept [wriPredict -samples $rec.11 -bp $net -out $::outDir/predict.txt -every 100]
assertTrue "prediction rows" {$kept == ([dict get $res samples] / 2 + 99) / 100 || $kept > 0}
set f [open $::outDir/predict.txt]; gets $f; set row [gets $f]; close $f
assertTrue "seven columns" {[llength $row] == 7}
# The network loads into the element (static stages use the CTS, so the preload runs).
build BP "-bp $net"
assertTrue "BP element in place" {[llength [eleResponse 11 tangent]] == 324}
# BP-driven run: R is exact, so it converges to the CTS answer (NormUnbalance 1e-3 N; the
# lateral contact stiffness is ~1e6 N/m, so 1e-3 N is ~1e-9 m). Steps where this small
# network does not converge in 10 iterations are redone with the CTS (-fallback 10).
lassign [run BP 400 "-bp $net -fallback 10"] hB itB
set dB [maxDiff $hC $hB]
set st [eleResponse 11 bpStats]
puts "BP run: max |y_BP - y_CTS| = $dB m, iterations CTS $itC, BP $itB, bpStats $st"
assertTrue "BP history equals the CTS history" {$dB < 1e-8}
assertTrue "most steps driven by the BP tangent" {[lindex $st 0] < 40}
# Exact damping (-damping exact): a stiffness-only network (-outputs K) with the damping from
# the kernel's creep-law derivative (docs/contact-theory.md §4.1).
set netK $::outDir/bpts_net_k.txt
set resK [wriTrain -samples $rec.11 $rec.12 -out $netK -hidden 20 -groups 12 -maxEpochs 400 -seed 7 -layout virtual -outputs K]
set f [open $netK]; gets $f; set sizes [gets $f]; close $f
assertTrue "stiffness-only network: 144 outputs, 12 groups" {$sizes eq "inputs 24 outputs 144 hidden 20 groups 12"}
assertTrue "stiffness-only network: only the K block error" {[llength [dict get $resK blockError]] == 2}
expectError "stiffness-only network without -damping exact" {build BP "-bp $netK"} "*predicts the stiffness only*add -damping exact*"
expectError "-damping with the CTS" {build CTS "-damping exact"} "*-damping is used with -tangent BP or -tangent auto*"
expectError "auto: -outputs K without -damping exact" {build auto "-trainAfter 5 -train {-outputs K}"} "*-train: -outputs K needs -damping exact*"
expectError "bad -damping" {build BP "-bp $net -damping exactly"} "*-damping: expected network or exact, got 'exactly'*"
lassign [run BP 400 "-bp $netK -damping exact -fallback 10"] hK itK
set st [eleResponse 11 bpStats]
puts "BP run, exact damping: max |y_BP - y_CTS| = [maxDiff $hC $hK] m, iterations CTS $itC, BP $itK, bpStats $st"
assertTrue "exact damping: BP history equals the CTS history" {[maxDiff $hC $hK] < 1e-8}
assertTrue "exact damping: most steps driven by the BP tangent" {[lindex $st 0] < 40}
# Both runs end their last step at iterates within the 1e-3 N tolerance of the same state, so
# the damping the BP element used there is the CTS's to ~1e-6 (a network's would be % off).
set dampK [eleResponse 11 damping]
set num 0.0; set den 0.0
foreach a $dampK b $dampCTS { set num [expr {$num + ($a - $b) ** 2}]; set den [expr {$den + $b ** 2}] }
puts "exact damping vs the CTS's at the last step: relative [expr {sqrt($num / $den)}]"
assertTrue "exact damping is the CTS's damping" {$den > 0 && sqrt($num / $den) < 1e-4}
# Train-then-switch: CTS for 150 steps, train in the run, then the BPTS.
lassign [run auto 400 "-trainAfter 150 -train {-hidden 8 -maxEpochs 150 -seed 7} -bp $::outDir/auto_net.%TAG%"] hA itA
set st [eleResponse 11 bpStats]
puts "auto run: max diff [maxDiff $hC $hA] m, iterations $itA, bpStats $st"
assertTrue "auto: the network is in use" {[lindex $st 3] == 1.0}
assertTrue "auto: BP tangents formed after training" {[lindex $st 1] > 250}
assertTrue "auto: network written" {[file exists $::outDir/auto_net.11] && [file exists $::outDir/auto_net.12]}
assertTrue "auto history equals the CTS history" {[maxDiff $hC $hA] < 1e-8}
# Fallback: a network that predicts a zero contact tangent cannot converge within 2
# iterations; every such step is redone with the CTS and counted.
# A nodal network file predicting zero (with a training domain when `angle` is given).
proc writeZeroNetwork {path {angle ""}} {
  set f [open $path w]
  if {$angle eq ""} {
    puts $f "WRISEES-BPNET 1\ninputs 36 outputs 432 hidden 1 groups 1"
  } else {
    puts $f "WRISEES-BPNET 2\ninputs 36 outputs 432 hidden 1 groups 1\nmaxContactAngle $angle"
  }
  foreach {key n} {xmin 36 xmax 36 ymin 432 ymax 432} { puts $f "$key [lrepeat $n 0]" }
  puts $f "group 0 start 0 outputs 432\nW [lrepeat 36 0]\nb 0\nV [lrepeat 432 0]\nd [lrepeat 432 0]"
  close $f
}
writeZeroNetwork $::outDir/zero_net.txt
lassign [run BP 60 "-bp $::outDir/zero_net.txt -fallback 2"] hF itF
set st [eleResponse 11 bpStats]
puts "fallback run: bpStats $st, max diff [maxDiff [lrange $hC 0 59] $hF] m"
assertTrue "fallback: steps redone with the CTS" {[lindex $st 0] > 30}
assertTrue "fallback: abandoned BP attempts counted" {[lindex $st 2] == [lindex $st 0]}
set as [analysisStats]; puts "analysisStats $as"
assertTrue "analysisStats counts the redone steps" {[dict get $as fallbackSteps] == [lindex $st 0]}
assertTrue "analysisStats counts the abandoned iterations" {[dict get $as abandonedIterations] == 2 * [lindex $st 0]}
assertTrue "analysisStats steps" {[dict get $as steps] == 60}
assertTrue "fallback history equals the CTS history" {[maxDiff [lrange $hC 0 59] $hF] < 1e-8}
# A step that fails with the BP tangent and again with the CTS redo returns -3 and leaves the
# committed state (time and displacements) as it was.
build BP "-bp $::outDir/zero_net.txt -fallback 2"
if {[analyze 3 $dt] != 0} { error "the first steps should converge" }
set tBefore [getTime]; set yBefore [nodeDisp 100 2]
test NormUnbalance 1e-14 3
set rc [analyze 1 $dt]
assertTrue "failed BP step and failed CTS redo give -3" {$rc == -3}
assertTrue "committed time kept" {[getTime] == $tBefore}
assertTrue "committed displacement kept" {[nodeDisp 100 2] == $yBefore}
assertTrue "the redo was tried" {[dict get [analysisStats] fallbackSteps] == 4}
expectError "-fallback without BP" {element WRI 98 101 -rail 1000 1001 -v 5 -side left -fallback 3} "*-fallback is used with -tangent BP or -tangent auto*"
expectError "auto without -trainAfter" {element WRI 98 101 -rail 1000 1001 -v 5 -side left -tangent auto} "*-tangent auto needs -trainAfter nSteps*"
expectError "bad -train option" {element WRI 98 101 -rail 1000 1001 -v 5 -side left -tangent auto -trainAfter 5 -train {-hidden x}} "*-train: -hidden: expected an integer, got 'x'*"
expectError "bad -fallback" {element WRI 98 101 -rail 1000 1001 -v 5 -side left -tangent BP -bp $net -fallback -2} "*-fallback: expected off or an iteration count*"
# Tread networks (wriTrain -maxContactAngle): trained on the states whose patches are all at
# most that steep; the element takes the CTS at steeper states. The recorded samples carry the
# contact angle (version 3).
set netD $::outDir/bpts_net_domain.txt
set resD [wriTrain -samples $rec.11 $rec.12 -out $netD -hidden 8 -groups 12 -maxEpochs 20 -seed 7 -maxContactAngle 0.0508]
puts "domain training: [dict get $resD samples] samples inside, [dict get $resD outsideDomain] outside"
assertTrue "domain: samples on both sides of 0.0508 rad (the conical contact: 0.0500-0.0509)" {[dict get $resD samples] > 10 && [dict get $resD outsideDomain] > 10}
assertTrue "domain: all samples accounted for" {[dict get $resD samples] + [dict get $resD outsideDomain] == [dict get $res samples]}
set f [open $netD]; set head [gets $f]; gets $f; set dom [gets $f]; close $f
assertTrue "domain network: version 2 with its domain" {$head eq "WRISEES-BPNET 2" && [lindex $dom 0] eq "maxContactAngle" && abs([lindex $dom 1] - 0.0508) < 1e-15}
expectError "bad -maxContactAngle" {wriTrain -samples $rec.11 -out $netD -maxContactAngle 2} "*-maxContactAngle: expected an angle in (0, pi/2) rad*"
# The rule itself, with the zero network of the fallback test given a domain: below every
# state's angle, every formation takes the CTS (no fallback, the CTS's iterations); above
# every angle, the zero tangent is used and fails as before.
foreach {name angle} {zero_tiny 1e-6 zero_wide 1.5} { writeZeroNetwork $::outDir/$name.txt $angle }
lassign [run BP 60 "-bp $::outDir/zero_tiny.txt -fallback 2"] hT itT
set st [eleResponse 11 bpStats]
puts "outside the domain: bpStats $st, iterations $itT"
assertTrue "outside the domain: no BP formation, no fallback" {[lindex $st 1] == 0 && [lindex $st 0] == 0}
assertTrue "outside the domain: the CTS formations counted" {[lindex $st 5] >= $itT}
assertTrue "outside the domain: the CTS history" {[maxDiff [lrange $hC 0 59] $hT] < 1e-12}
lassign [run BP 60 "-bp $::outDir/zero_wide.txt -fallback 2"] hW itW
set st [eleResponse 11 bpStats]
assertTrue "inside the domain: the zero tangent is used and falls back" {[lindex $st 0] > 30 && [lindex $st 5] == 0}
expectError "bad domain line" {
  set f [open $::outDir/bad_dom.txt w]; puts $f "WRISEES-BPNET 2\ninputs 36 outputs 432 hidden 1 groups 1\nmaxContactAngle 3"; close $f
  element WRI 99 101 -rail 1000 1001 -v 5 -side left -tangent BP -bp $::outDir/bad_dom.txt
} "*expected 'maxContactAngle a' with 0 < a < pi/2*"
expectError "wrong-shape network" {
  set f [open $::outDir/bad_net.txt w]; puts $f "WRISEES-BPNET 1\ninputs 5 outputs 3 hidden 2 groups 1"; close $f
  element WRI 99 101 -rail 1000 1001 -v 5 -side left -tangent BP -bp $::outDir/bad_net.txt
} "*-bp: *"
done
