# The BPTS pipeline on the conical wheelset on rigid rails: record samples with the CTS,
# train the BP network (small network, few epochs to keep the suite fast), load it with
# -tangent BP. (BP-driven runs are not asserted yet: see the issue 5 note.)
source testlib.tcl
set tanG 0.05; set r0 0.43; set V 5.0; set dt 0.004; set Rc 0.3; set axleLoad 1.0e5; set y0 2.0e-3
proc build {tangent {extra {}}} {
  global tanG r0 V Rc axleLoad y0
  wipe
  model BasicBuilder -ndm 3 -ndf 6
  set rails {}
  foreach side {1 -1} base {1000 2000} {
    set list {}
    for {set i 0} {$i <= 25} {incr i} {
      node [expr {$base + $i}] [expr {1.0 * $i}] [expr {$side * 0.75}] 0.0
      fix [expr {$base + $i}] 1 1 1 1 1 1
      lappend list [expr {$base + $i}]
    }
    lappend rails $list
  }
  set z [expr {$r0 - 2.0e-5}]
  node 100 2.0 0.0 $z -mass 933 933 933 461.4 61.6 461.4
  node 101 2.0 0.75 $z
  node 102 2.0 -0.75 $z
  geomTransf Linear 1 0 0 1
  element elasticBeamColumn 1 100 101 0.0314 2.06e11 7.9e10 1.57e-4 7.85e-5 7.85e-5 1
  element elasticBeamColumn 2 100 102 0.0314 2.06e11 7.9e10 1.57e-4 7.85e-5 7.85e-5 1
  foreach tag {11 12} wheel {101 102} side {left right} list $rails {
    set opts [string map [list %TAG% $tag] $extra]
    element WRI $tag $wheel -rail {*}$list -v $V -side $side -wheel conical $tanG \
        -railProfile circle $Rc -cant 0 -r0 $r0 -creep kalker -tangent $tangent {*}$opts
  }
  fix 100 1 0 0 0 0 0
  timeSeries Constant 1
  pattern Plain 1 1 { load 100 0 0 [expr {-$axleLoad}] 0 0 0 }
  pattern Plain 2 1 { sp 100 2 $y0; sp 100 5 0.0; sp 100 6 0.0 }
  constraints Transformation; numberer RCM; system SparseGeneral
  test NormUnbalance 1e-6 30; algorithm Newton; integrator LoadControl 1.0
  analysis Static
  if {[analyze 1] != 0} { error "static preload failed" }
  loadConst -time 0.0
  remove loadPattern 2
  wipeAnalysis
  constraints Transformation; numberer RCM; system SparseGeneral
  test NormUnbalance 1e-3 60; algorithm Newton; integrator Newmark 0.5 0.25
  analysis Transient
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
