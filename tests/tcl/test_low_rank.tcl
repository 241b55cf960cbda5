# The low-rank solve (docs/fe-core.md §5b) gives the same iterates as refactorising the whole
# matrix (`system … -fullFactor`): a simply supported beam carrying a P-Delta column (the only
# state-dependent element), transient with every algorithm and several solvers; a static
# model whose tip is held only by the nonlinear element (singular linear part, the shifted
# split); and the counters that show which path ran.
source testlib.tcl

proc transient {algo system {sysOpts ""} {dts 0.002}} {
  beamWithColumn
  timeSeries Path 1 -dt 0.01 -values {0 1 0.5 -1 0 0.3 0 1}
  pattern Plain 1 1 { load 21 2.0e4 -6.0e5 0; load 11 0 -1e4 0 }
  constraints Plain; numberer RCM; system $system {*}$sysOpts
  test NormUnbalance 1e-6 30; eval algorithm $algo
  integrator Newmark 0.5 0.25; analysis Transient
  set h {}
  for {set i 0} {$i < 60} {incr i} {
    set dt [lindex $dts [expr {$i % [llength $dts]}]]
    if {[analyze 1 $dt] != 0} { error "$algo $system $sysOpts: step $i failed" }
    lappend h [nodeDisp 21 1] [nodeDisp 21 2] [nodeDisp 11 3]
  }
  return [list $h [analysisStats]]
}

foreach algo {Newton ModifiedNewton KrylovNewton NewtonLineSearch {Newton -initialThenCurrent}} {
  lassign [transient $algo UmfPack -fullFactor] ref refStats
  lassign [transient $algo UmfPack] h st
  compareHistories "$algo" $h $ref "the full factorisation"
  assertTrue "$algo: the full run used no low-rank formation" {[dict get $refStats lowRankFormations] == 0}
  assertTrue "$algo: the low-rank run formed through the update" {[dict get $st lowRankFormations] > 0}
  assertTrue "$algo: one linear factorisation for the whole run" {[dict get $st linearFactorizations] == 1}
  assertTrue "$algo: 3 active equations (the column top, node 21)" {[dict get $st lowRankEquations] == 3}
  # tangentSeconds' low-rank parts: each measured, together within it; none on the full path
  set parts [expr {[dict get $st blockSeconds] + [dict get $st columnSeconds] + [dict get $st capacitanceSeconds]}]
  assertTrue "$algo: the formation's parts timed ([dict get $st blockSeconds] [dict get $st columnSeconds] [dict get $st capacitanceSeconds])" \
    {[dict get $st blockSeconds] > 0 && [dict get $st columnSeconds] > 0 && [dict get $st capacitanceSeconds] > 0}
  assertTrue "$algo: the parts within tangentSeconds ($parts of [dict get $st tangentSeconds])" {$parts <= [dict get $st tangentSeconds]}
  assertTrue "$algo: no low-rank parts on the full path" \
    {[dict get $refStats blockSeconds] == 0 && [dict get $refStats columnSeconds] == 0 && [dict get $refStats capacitanceSeconds] == 0}
}
# A factorisation kept across a change of dt (Newton -factorOnce, ModifiedNewton): the
# shortcut residual needs the factorised coefficients to be the current ones, else it must
# assemble in full (a wrong residual here would change the history).
foreach algo {{Newton -factorOnce} ModifiedNewton} {
  lassign [transient $algo UmfPack -fullFactor {0.002 0.0018}] ref refStats
  lassign [transient $algo UmfPack "" {0.002 0.0018}] h st
  compareHistories "$algo, changing dt" $h $ref "the full factorisation"
}
# The same with the other solver kinds (ProfileSPD: the P-Delta block is symmetric).
lassign [transient Newton UmfPack -fullFactor] ref refStats
assertTrue "full run refactorises every iteration" {[dict get $refStats factorizations] == [dict get $refStats iterations]}
foreach system {SparseGeneral ProfileSPD FullGeneral BandGeneral} {
  lassign [transient Newton $system] h st
  compareHistories "Newton/$system" $h $ref "the full factorisation"
  assertTrue "$system: no full factorisation" {[dict get $st factorizations] == 0}
}

# The first residual of a step formed from the committed one (docs/fe-core.md §5b): with the
# P-Delta column (low-rank path) and without it (all-linear), Rayleigh damping on masses and
# stiffness, loads that change every step, a load pattern added between two analyze calls
# (its load jumps in at once): the same history as -fullFactor (which assembles every
# residual from the elements).
proc incremental {withColumn sysOpts {predictor kept}} {
  beamWithColumn
  if {!$withColumn} { remove element 200 }
  timeSeries Path 1 -dt 0.01 -values {0 1 0.5 -1 0 0.3 0 1}
  pattern Plain 1 1 { load 21 2.0e4 -6.0e5 0; load 11 0 -1e4 0 }
  constraints Plain; numberer RCM; system UmfPack {*}$sysOpts
  test NormUnbalance 1e-6 30; algorithm Newton
  integrator Newmark 0.5 0.25 -predictor $predictor; analysis Transient
  set h {}
  for {set i 0} {$i < 30} {incr i} {
    if {[analyze 1 0.002] != 0} { error "incremental $withColumn $sysOpts: step $i failed" }
    lappend h [nodeDisp 21 1] [nodeDisp 21 2] [nodeDisp 11 3] [nodeVel 31 2]
  }
  timeSeries Linear 2
  pattern Plain 2 2 { load 31 0 3e4 0 }
  for {set i 0} {$i < 30} {incr i} {
    if {[analyze 1 0.002] != 0} { error "incremental $withColumn $sysOpts: step [expr {$i + 30}] failed" }
    lappend h [nodeDisp 21 1] [nodeDisp 21 2] [nodeDisp 11 3] [nodeVel 31 2]
  }
  return [list $h [analysisStats]]
}
foreach withColumn {1 0} what {"P-Delta column (low-rank)" "all-linear"} {
  lassign [incremental $withColumn -fullFactor] ref refStats
  lassign [incremental $withColumn ""] h st
  compareHistories "incremental first residual, $what" $h $ref "the full factorisation"
  # With the column a wrong first residual would still converge (the accepted residual is
  # assembled), in more iterations: they must be the same. (All-linear, -fullFactor assembles
  # the residual after each exact solve, whose round-off sometimes costs a second iteration
  # at this 1e-6 N tolerance; the default's R − A x does not: 91 vs 60 here.)
  if {$withColumn} {
    # The accepted residual of each step from K, C, M of the linear part (no element update).
    assertTrue "$what: residuals from the matrices ([dict get $st matrixResiduals])" {[dict get $st matrixResiduals] >= 50}
    assertTrue "$what: commits leave the linear elements ([dict get $st lazyCommits])" {[dict get $st lazyCommits] >= 50}
    assertTrue "$what: -fullFactor forms none" {[dict get $refStats matrixResiduals] == 0}
    assertTrue "$what: same iterations ([dict get $st iterations] vs [dict get $refStats iterations])" {[dict get $st iterations] == [dict get $refStats iterations]}
  }
  assertTrue "$what: -fullFactor assembles every residual" {[dict get $refStats incrementalResiduals] == 0}
  assertTrue "$what: most first residuals incremental ([dict get $st incrementalResiduals] of 60)" {[dict get $st incrementalResiduals] >= 50}
}
# An extrapolated predictor (U + dt V) moves U: the first residual takes the K term as well,
# and still no linear element is updated at the predictor (elementPasses: -fullFactor updates
# every element at every push; the shortcut path only where a step starts after the pattern
# was added and at the check every 100 steps).
foreach withColumn {1 0} what {"P-Delta column (low-rank)" "all-linear"} {
  lassign [incremental $withColumn -fullFactor extrapolated] ref refStats
  lassign [incremental $withColumn "" extrapolated] h st
  compareHistories "extrapolated predictor, $what" $h $ref "the full factorisation"
  assertTrue "extrapolated, $what: -fullFactor updates every element each step ([dict get $refStats elementPasses])" {[dict get $refStats elementPasses] >= 60}
  assertTrue "extrapolated, $what: element passes at most 3 ([dict get $st elementPasses])" {[dict get $st elementPasses] <= 3}
  assertTrue "extrapolated, $what: first residuals from the matrices ([dict get $st matrixResiduals])" {[dict get $st matrixResiduals] >= 55}
  if {$withColumn} {
    assertTrue "extrapolated, $what: same iterations ([dict get $st iterations] vs [dict get $refStats iterations])" {[dict get $st iterations] == [dict get $refStats iterations]}
  }
}

# An all-linear model's elements are not updated after an exact correction, nor at the commit
# (docs/fe-core.md §5b, "Linear elements between steps"): whatever reads them — an element
# recorder, eleResponse, reactions, print, a removed element's neighbours, a wiped analysis —
# sees them brought up to date first. Same numbers as -fullFactor, which updates them always.
proc lazy {sysOpts tag withRecorder} {
  beamWithColumn
  remove element 200
  timeSeries Path 1 -dt 0.01 -values {0 1 0.5 -1 0 0.3 0 1}
  pattern Plain 1 1 { load 21 2.0e4 -6.0e5 0; load 11 0 -1e4 0 }
  # (A recorder reads the elements at every commit; without one they stay behind until read.)
  if {$withRecorder} { recorder Element -file $::outDir/lazy_$tag.out -time -ele 20 localForce }
  constraints Plain; numberer RCM; system UmfPack {*}$sysOpts
  test NormUnbalance 1e-6 30; algorithm Newton
  integrator Newmark 0.5 0.25; analysis Transient
  # Each reader right after steps that left the elements behind.
  if {[analyze 40 0.002] != 0} { error "lazy $sysOpts: analyze failed" }
  reactions
  set out [list [nodeReaction 1 2] [nodeReaction 41 2]]
  if {[analyze 5 0.002] != 0} { error "lazy $sysOpts: analyze failed" }
  lappend out {*}[eleResponse 20 localForce]
  if {[analyze 5 0.002] != 0} { error "lazy $sysOpts: analyze failed" }
  set st [analysisStats]
  wipeAnalysis
  lappend out {*}[eleResponse 10 localForce]
  constraints Plain; numberer RCM; system UmfPack {*}$sysOpts
  test NormUnbalance 1e-6 30; algorithm Newton
  integrator Newmark 0.5 0.25; analysis Transient
  if {[analyze 5 0.002] != 0} { error "lazy $sysOpts: analyze failed" }
  remove element 40
  lappend out {*}[eleResponse 39 localForce]
  remove recorders
  return [list $out $st]
}
lassign [lazy -fullFactor full 0] ref refStats
lassign [lazy "" lazy 0] out st
compareHistories "element forces and reactions read after lazy commits" $out $ref "the full factorisation"
lazy -fullFactor full 1
lazy "" lazy 1
set recFull [readRows $::outDir/lazy_full.out]
set recLazy [readRows $::outDir/lazy_lazy.out]
assertTrue "element recorder: 55 rows each" {[llength $recFull] == 55 && [llength $recLazy] == 55}
compareHistories "element recorder after lazy commits" [concat {*}$recLazy] [concat {*}$recFull] "the full factorisation"
assertTrue "commits left the elements for later ([dict get $st lazyCommits] of 50)" {[dict get $st lazyCommits] >= 40}
assertTrue "-fullFactor: no lazy commit" {[dict get $refStats lazyCommits] == 0}

# Static: the tip node 42 is held only by the P-Delta element 300, so the linear part is
# singular; the split moves a diagonal shift from the update into the linear part.
proc static {sysOpts} {
  wipe
  model BasicBuilder -ndm 2 -ndf 3
  for {set i 0} {$i <= 20} {incr i} { node [expr {$i + 1}] [expr {$i * 0.5}] 0.0 }
  node 42 10.5 0.0
  fix 1 1 1 1
  geomTransf Linear 1; geomTransf PDelta 2
  for {set i 1} {$i <= 20} {incr i} { element elasticBeamColumn $i $i [expr {$i + 1}] 0.02 2e11 4e-4 1 }
  element elasticBeamColumn 300 21 42 0.02 2e11 4e-4 2
  timeSeries Linear 1
  pattern Plain 1 1 { load 42 -2.0e5 3.0e3 0 }
  constraints Plain; numberer RCM; system UmfPack {*}$sysOpts
  test NormDispIncr 1e-12 30; algorithm Newton; integrator LoadControl 0.25; analysis Static
  if {[analyze 4] != 0} { error "static $sysOpts failed" }
  return [list [nodeDisp 42 1] [nodeDisp 42 2] [nodeDisp 42 3] [analysisStats]]
}
lassign [static -fullFactor] ux uy rz st0
lassign [static ""] vx vy sz st
assertClose "static ux" $vx $ux 1e-9
assertClose "static uy" $vy $uy 1e-9
assertClose "static rz" $sz $rz 1e-9
assertTrue "compression amplifies the tip deflection" {$uy > 3.0e3 * 10.5**3 / (3 * 2e11 * 4e-4)}
assertTrue "singular linear part: shifted split used" {[dict get $st shiftedFactorizations] >= 1}
assertTrue "static: no full factorisation" {[dict get $st factorizations] == 0}
done
