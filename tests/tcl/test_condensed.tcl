# Condensed iterations (docs/fe-core.md §5d) change only the order of the arithmetic: the same
# histories and iteration counts as `system … -fullIterations` (every correction formed whole,
# every node pushed each iteration) for every algorithm and test kind, across a change of dt,
# after a failed step (its pending corrections must be dropped, not added later), for an
# all-linear model (nodes pushed once per step) and for the wheelset's two WRI elements.
source testlib.tcl  ;# also beamWithColumn, compareHistories

proc run {algo testKind sysOpts {dts 0.002} {withColumn 1} {failAt -1}} {
  beamWithColumn $withColumn
  timeSeries Path 1 -dt 0.01 -values {0 1 0.5 -1 0 0.3 0 1}
  pattern Plain 1 1 { load 21 2.0e4 -6.0e5 0; load 11 0 -1e4 0 }
  constraints Plain; numberer RCM; system UmfPack {*}$sysOpts
  set tol [expr {$testKind eq "NormUnbalance" ? 1e-6 : $testKind eq "NormDispIncr" ? 1e-13 : 1e-16}]
  test $testKind $tol 30; eval algorithm $algo
  integrator Newmark 0.5 0.25; analysis Transient
  set h {}
  for {set i 0} {$i < 60} {incr i} {
    set dt [lindex $dts [expr {$i % [llength $dts]}]]
    if {$i == $failAt} {
      # A step that cannot converge (25 times the time step, two iterations allowed): the
      # committed state must stay, and the next steps must not see the failed attempt's
      # corrections (large ones: the second is a P-Delta correction of a 25-fold step).
      set before [list [nodeDisp 21 1] [nodeDisp 11 2] [nodeVel 31 2]]
      test $testKind 1e-30 2
      set rc [analyze 1 [expr {25 * $dt}]]
      assertTrue "$algo $sysOpts: the forced failure fails ($rc)" {$rc < 0}
      assertTrue "$algo $sysOpts: committed state kept" {$before eq [list [nodeDisp 21 1] [nodeDisp 11 2] [nodeVel 31 2]]}
      test $testKind $tol 30
    }
    if {[analyze 1 $dt] != 0} { error "$algo $testKind $sysOpts: step $i failed" }
    # Node 11 and 31 are off the column's equations: read after each step, they show that the
    # pending corrections reached every node at the commit.
    lappend h [nodeDisp 21 1] [nodeDisp 21 2] [nodeDisp 11 2] [nodeVel 31 2] [nodeAccel 31 2]
  }
  return [list $h [analysisStats]]
}

foreach algo {Newton ModifiedNewton KrylovNewton NewtonLineSearch} {
  foreach testKind {NormUnbalance NormDispIncr EnergyIncr} {
    lassign [run $algo $testKind -fullIterations] ref refStats
    lassign [run $algo $testKind ""] h st
    compareHistories "$algo/$testKind" $h $ref -fullIterations
    assertTrue "$algo/$testKind: same iterations ([dict get $st iterations] vs [dict get $refStats iterations])" \
        {[dict get $st iterations] == [dict get $refStats iterations]}
    assertTrue "$algo/$testKind: -fullIterations condenses nothing" {[dict get $refStats condensedCorrections] == 0}
    # Newton and ModifiedNewton apply the solve's own correction; line search and Krylov
    # change it (so they read it, and take the explicit path).
    if {$algo in {Newton ModifiedNewton}} {
      assertTrue "$algo/$testKind: corrections condensed ([dict get $st condensedCorrections])" \
          {[dict get $st condensedCorrections] >= 30}
    }
  }
}
# A change of dt every step: new integrator coefficients refactorise the linear part, whose
# columns the pending corrections need (they are added first).
lassign [run Newton NormUnbalance -fullIterations {0.002 0.0018}] ref refStats
lassign [run Newton NormUnbalance "" {0.002 0.0018}] h st
compareHistories "Newton, changing dt" $h $ref -fullIterations
assertTrue "changing dt: corrections condensed" {[dict get $st condensedCorrections] >= 30}
# A failed step in the middle.
lassign [run Newton NormUnbalance -fullIterations 0.002 2 25] ref refStats
lassign [run Newton NormUnbalance "" 0.002 2 25] h st
compareHistories "Newton, nonlinear damper, a failed step at 25" $h $ref -fullIterations
assertTrue "nonlinear damper: corrections condensed" {[dict get $st condensedCorrections] >= 30}
# All-linear: no condensed correction, but the nodes are pushed once per step.
lassign [run Newton NormUnbalance -fullIterations 0.002 0] ref refStats
lassign [run Newton NormUnbalance "" 0.002 0] h st
compareHistories "all-linear" $h $ref -fullIterations
assertTrue "all-linear: nothing to condense" {[dict get $st condensedCorrections] == 0}

# The wheelset example (two WRI elements on the seven-span bridge): recorded histories and
# iteration counts, condensed against -fullIterations.
set nSteps 60
set example [file normalize [file join [pwd] .. .. examples wheelset wheelset.tcl]]
set exe [info nameofexecutable]
proc runExample {dir sysOpts} {
  global exe example nSteps
  file delete -force $dir
  return [exec $exe $example CTS $nSteps $dir 0.6 "" "" $sysOpts 2>@1]
}
set outC [runExample $::outDir/ws_condensed ""]
set outF [runExample $::outDir/ws_fulliter -fullIterations]
foreach file {left_wheel_disp.out left_wheel_accel.out contact_left.out contact_right.out} {
  set a [readRows $::outDir/ws_condensed/$file]
  set b [readRows $::outDir/ws_fulliter/$file]
  assertTrue "wheelset $file: same number of records" {[llength $a] == [llength $b] && [llength $a] >= $nSteps}
  for {set c 1} {$c < [llength [lindex $a 0]]} {incr c} {
    lassign [columnDiff $a $b $c b] worst scale
    set tol [expr {[string match contact* $file] ? 2e-6 : [string match *accel* $file] ? 1e-8 : 1e-9}]
    assertTrue "wheelset $file column $c: max diff $worst of $scale" {$worst <= $tol * $scale + 1e-300}
  }
}
regexp {(\d+) iterations} $outC -> itC
regexp {(\d+) iterations} $outF -> itF
assertTrue "wheelset: same Newton iterations ($itC vs $itF)" {$itC == $itF}
done
