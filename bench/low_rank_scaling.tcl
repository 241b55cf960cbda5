# Where the time of a Newton step goes, and how it grows with the model: the paper's wheelset
# (as in examples/wheelset/wheelset.tcl) on the bridge of 7, 14 and 28 spans, and 1, 2, 4 and 8
# wheelsets on the seven-span bridge, with the low-rank solve (docs/fe-core.md §5b); the
# seven-span single wheelset also with a full refactorisation per iteration for comparison.
#
#   wrisees bench/low_rank_scaling.tcl ?nSteps? ?fullSteps? ?cases? ?variants?
#
# nSteps     transient steps of 1 ms per case (default 300)
# fullSteps  steps of the -fullFactor reference run (default 100; 0 skips it)
# cases      list of {spans wheelsets} (default {7 1} {14 1} {28 1} {7 2} {7 4} {7 8})
# variants   list of {label systemOptions} run one after the other for each case; default
#            {{"low-rank, full iterations" -fullIterations} {low-rank ""}}: every iteration
#            forming the whole correction and pushing every node (docs/fe-core.md §5b), then
#            the condensed iterations (§5d, the default). `-wholeBlocks` takes every WRI block
#            whole (k = 18 per wheel instead of 9 with the CTS, 12 with a BP tangent);
#            `-denseCapacitance` factorises the capacitance matrix by one LU instead of
#            splitting it at cross-sections (§5f).
# Prints one markdown table row per case: equations, active equations m, capacitance order k,
# its dense leaves and the separators' equations at the last formation (§5f), the first transient
# step (set-up included), then over the other steps: ms per step and per iteration, and the
# per-iteration ms of element state, residual, tangent (incl. the low-rank formation), solve
# and commit (no recorders here).
set nSteps    [expr {$argc > 0 ? [lindex $argv 0] : 300}]
set fullSteps [expr {$argc > 1 ? [lindex $argv 1] : 100}]
set cases     [expr {$argc > 2 ? [lindex $argv 2] : {{7 1} {14 1} {28 1} {7 2} {7 4} {7 8}}}]
set variants  [expr {$argc > 3 ? [lindex $argv 3] : {{"low-rank, full iterations" -fullIterations} {low-rank ""}}}]
source [file join [file dirname [info script]] .. examples bridge seven_span_model.tcl]

source [file join [file dirname [info script]] .. examples wheelset wheelset_parts.tcl]

proc runCase {spans nWheelsets steps sysOpts} {
  buildSevenSpan 0.6 $spans
  geomTransf Linear 90 0 0 1
  timeSeries Linear 1
  pattern Plain 1 1 {
    for {set k 0} {$k < $nWheelsets} {incr k} { addWheelset $k [expr {3.0 + 2.5 * $k}] }
  }
  pattern Plain 2 1 {
    for {set k 0} {$k < $nWheelsets} {incr k} {
      set c [expr {100 + 10 * $k}]
      sp $c 2 1.0e-3; sp $c 5 0.0; sp $c 6 0.0
    }
  }
  constraints Transformation; numberer RCM; system UmfPack {*}$sysOpts
  test NormUnbalance 0.1 30; algorithm Newton; integrator LoadControl 0.1
  analysis Static
  if {[analyze 10] != 0} { error "static stage failed ($spans spans, $nWheelsets wheelsets)" }
  loadConst -time 0.0
  remove loadPattern 2
  wipeAnalysis
  constraints Transformation; numberer RCM; system SparseGeneral {*}$sysOpts
  test NormUnbalance 0.1 20; algorithm Newton; integrator Newmark 0.5 0.25
  analysis Transient
  # The first step sets everything up (maps, patterns, the linear part's factorisation, the
  # first columns): timed apart, so the rows show the cost per step of a long run.
  set t0 [clock microseconds]
  if {[analyze 1 0.001] != 0} { error "first step failed ($spans spans, $nWheelsets wheelsets)" }
  set setup [expr {([clock microseconds] - $t0) * 1e-6}]
  set st0 [analysisStats]
  set t0 [clock microseconds]
  for {set i 1} {$i < $steps} {incr i} {
    if {[analyze 1 0.001] != 0} {
      algorithm NewtonLineSearch
      set rc [analyze 1 0.001]
      algorithm Newton
      if {$rc != 0} { error "step [expr {$i + 1}] failed ($spans spans, $nWheelsets wheelsets $sysOpts)" }
    }
  }
  set wall [expr {([clock microseconds] - $t0) * 1e-6}]
  set st [analysisStats]
  dict for {k v} $st {
    if {$k ni {equations lowRankEquations capacitanceSize capacitanceLeaves separatorEquations}} { dict set st $k [expr {$v - [dict get $st0 $k]}] }
  }
  set neq [dict get $st equations]
  return [list $wall $st $neq $setup]
}

proc row {label spans nW steps sysOpts} {
  lassign [runCase $spans $nW $steps $sysOpts] wall st neq setup
  set its [dict get $st iterations]
  set steps [dict get $st steps]
  set ms [expr {1e3 * $wall / $steps}]
  set per [expr {1e3 / $its}]
  set cells {}
  foreach k {elementSeconds residualSeconds tangentSeconds solveSeconds commitSeconds} {
    lappend cells [format %.3f [expr {[dict get $st $k] * $per}]]
  }
  puts stdout [format "| %s | %d | %d | %d | %d | %d | %d | %d | %.2f | %.2f | %.2f | %.3f | %s |" $label $spans $nW $neq \
      [dict get $st lowRankEquations] [dict get $st capacitanceSize] \
      [dict get $st capacitanceLeaves] [dict get $st separatorEquations] $setup [expr {double($its) / $steps}] $ms [expr {1e3 * $wall / $its}] [join $cells " | "]]
  flush stdout
  return $ms
}

puts stdout "| solve | spans | wheelsets | equations | m | k | leaves | separators | first step (s) | iterations/step | ms/step | ms/iteration | element | residual | tangent | solve | commit |"
puts stdout "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
if {$fullSteps > 0} { set full [row "full refactorisation" 7 1 $fullSteps -fullFactor] }
foreach c $cases {
  lassign $c spans nW
  foreach v $variants {
    lassign $v label opts
    set ms [row $label $spans $nW $nSteps $opts]
  }
  if {$spans == 7 && $nW == 1} { set low $ms }
}
if {[info exists full] && [info exists low]} {
  puts stdout "\nseven spans, one wheelset: full / low-rank time per step = [format %.1f [expr {$full / $low}]]"
}
