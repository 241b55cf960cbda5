# The examples' transient loop (examples/common/transient_driver.tcl): a step that the run's
# algorithm does not converge is retried with a line search, and the run then goes on with its
# own algorithm (until 2026-12-25 it went on with Newton whatever the script had chosen).
source testlib.tcl
source [file join .. .. examples common transient_driver.tcl]

# One mass on a spring, forced: every step converges at once; the wrapped analyze fails the
# first attempt of step 3, so that the driver retries it.
proc oscillator {} {
  wipe
  model basic -ndm 1 -ndf 1
  node 1 0.0; node 2 0.0 -mass 10.0
  fix 1 1
  uniaxialMaterial Elastic 1 1000.0
  element zeroLength 1 1 2 -mat 1 -dir 1
  timeSeries Trig 1 0.0 1.0 0.25
  pattern Plain 1 1 { load 2 100.0 }
  constraints Plain; numberer Plain; system UmfPack
  test NormUnbalance 1e-8 10
  integrator Newmark 0.5 0.25
}
rename analyze realAnalyze
rename algorithm realAlgorithm
set ::analyzeCalls 0
set ::algorithms {}
proc analyze {args} {
  incr ::analyzeCalls
  if {$::analyzeCalls == 3} { return -3 }
  return [realAnalyze {*}$args]
}
proc algorithm {args} {
  lappend ::algorithms $args
  return [realAlgorithm {*}$args]
}

# The run's algorithm may carry options (a list of the command's words): they come back too.
foreach alg {ModifiedNewton Newton {ModifiedNewton -reformRatio 0.3}} {
  oscillator
  set ::analyzeCalls 0
  set ::algorithms {}
  algorithm {*}$alg
  analysis Transient
  set f [file join $outDir driver_[join $alg _].out]
  set r [runTransient 5 0.01 $f "driver ($alg)" {} linesearch $alg]
  assertTrue "$alg: five steps, one retried ($r)" {[dict get $r done] == 5 && [dict get $r retries] == 1 && [dict get $r failed] == 0}
  assertTrue "$alg: the retry's line search, then the run's own algorithm ($::algorithms)" {$::algorithms eq [list $alg NewtonLineSearch $alg]}
}
# The default is Newton; an algorithm the driver does not know is refused.
oscillator
set ::analyzeCalls 0
set ::algorithms {}
algorithm Newton
analysis Transient
set r [runTransient 4 0.01 [file join $outDir driver_default.out] "driver (default)" {}]
assertTrue "default: back to Newton after the retry ($::algorithms)" {$::algorithms eq {Newton NewtonLineSearch Newton}}
expectError "driver: an unknown algorithm" {runTransient 1 0.01 [file join $outDir driver_bad.out] "driver" {} linesearch Linear} \
  "*runTransient: algorithm must be Newton or ModifiedNewton (with its options), got 'Linear'*"
# A step that neither the algorithm nor the line search converges is sub-stepped (two halves);
# the second half is the same Δt as the first (not the remaining 0.005 − 1e-18 s), so the
# linear model is factorised for three Δt's in all (0.01, 0.005, 0.01 again), not four.
oscillator
algorithm Newton
analysis Transient
set ::algorithms {}
set ::analyzeCalls 0
set ::failCalls {3 4}
proc analyze {args} {
  incr ::analyzeCalls
  if {$::analyzeCalls in $::failCalls} { return -3 }
  return [realAnalyze {*}$args]
}
set f0 [dict get [analysisStats] factorizations]
set r [runTransient 5 0.01 [file join $outDir driver_substep.out] "driver (sub-steps)" {}]
assertTrue "sub-stepped: five steps, one sub-stepped ($r)" {[dict get $r done] == 5 && [dict get $r substepped] == 1 && [dict get $r failed] == 0}
assertClose "sub-stepped: the time at the end" [getTime] 0.05 1e-12
set nf [expr {[dict get [analysisStats] factorizations] - $f0}]
assertTrue "sub-stepped: three Δt's factorised ($nf factorisations)" {$nf == 3}
puts "ok: $::nChecks checks"
