# Shared by the many-wheelset low-rank tests: nW of the paper's wheelsets 2.5 m apart on a
# two-span bridge, a static stage (wheels held only by their contacts, a lateral kick on the
# first axle), then nSteps transient steps of 1 ms, both with `system … {*}$sysOpts`.
# `extra` is evaluated after the wheelsets are built (more elements); `approach` m of rails run on
# beyond both abutments (buildSevenSpan's) and the first wheelset stands at x0 (the bridge spans
# 0 to 2 Ls; a negative x0 or one past the bridge puts wheels on an approach). Returns {history stats}:
# per step the axle centres' vertical and lateral displacements and the left wheels' vertical
# ones; the static stage's analysisStats go to ::staticStats($sysOpts).
source [file join [pwd] .. .. examples bridge seven_span_model.tcl]
source [file join [pwd] .. .. examples wheelset wheelset_parts.tcl]

proc wheelsetsOnBridge {nW sysOpts nSteps {extra {}} {approach 0} {x0 3.0}} {
  buildSevenSpan 0.6 2 $approach
  geomTransf Linear 90 0 0 1
  timeSeries Linear 1
  pattern Plain 1 1 { for {set k 0} {$k < $nW} {incr k} { addWheelset $k [expr {$x0 + 2.5 * $k}] } }
  uplevel #0 $extra
  pattern Plain 2 1 {
    for {set k 0} {$k < $nW} {incr k} { set c [expr {100 + 10 * $k}]; sp $c 5 0.0; sp $c 6 0.0 }
    sp 100 2 1.0e-3
  }
  constraints Transformation; numberer RCM; system UmfPack {*}$sysOpts
  test NormUnbalance 0.1 30; algorithm Newton; integrator LoadControl 0.1
  analysis Static
  if {[analyze 10] != 0} { error "static stage failed ($sysOpts)" }
  set ::staticStats($sysOpts) [analysisStats]
  loadConst -time 0.0
  remove loadPattern 2
  wipeAnalysis
  constraints Transformation; numberer RCM; system SparseGeneral {*}$sysOpts
  test NormUnbalance 0.1 20; algorithm Newton; integrator Newmark 0.5 0.25
  analysis Transient
  set h {}
  for {set i 0} {$i < $nSteps} {incr i} {
    if {[analyze 1 0.001] != 0} { error "step [expr {$i + 1}] failed ($sysOpts)" }
    for {set k 0} {$k < $nW} {incr k} {
      set c [expr {100 + 10 * $k}]
      lappend h [nodeDisp $c 2] [nodeDisp $c 3] [nodeDisp [expr {$c + 1}] 3]
    }
  }
  return [list $h [analysisStats]]
}
