# One row of the EN 1991-2 study (docs/study.md): a train crossing the seven-span bridge as
# moving axle loads at one speed, the whole crossing plus a free-vibration tail, and the
# quantities the verdict needs per span — peak deck acceleration (low-passed at
# max(30 Hz, 1.5 f0, f3), EN 1990 A2.4.4.2.1) and peak mid-span deflection.
#
#   wrisees examples/study/en1991_2/run_one.tcl train speedKmh outDir ?tail? ?dt?
#
# train     HSLM-A1 … HSLM-A10 or a train file (docs/trains.md); half of each axle load per rail
# speedKmh  km/h (> 0)
# outDir    written through outDir.tmp and renamed at the end, with a file `done`: a killed run
#           leaves no outDir (a re-run redoes it), a finished one is never half-written
# tail      seconds of free vibration after the last axle has left (default 1.0)
# dt        time step [s] (default 0.002: 16 steps per period at 30 Hz)
#
# Damping (EN 1991-2 Table 6.6, prestressed concrete, L = 32.6 m >= 20 m: 1.0 %; no Δζ for
# L >= 30 m) by Rayleigh at the first bending frequency and at the filter's cut, on top of the
# fasteners' and bearings' own dampers.
source [file join [file dirname [info script]] .. .. common numbers.tcl]
proc runOneFail {msg} { error "run_one.tcl: $msg" }
if {$argc < 3 || $argc > 5} { runOneFail "usage: run_one.tcl train speedKmh outDir ?tail? ?dt?" }
lassign $argv train speedKmh outDir tail dt
if {$tail eq ""} { set tail 1.0 }
if {$dt eq ""} { set dt 0.002 }
foreach {name v lo} [list speedKmh $speedKmh 0 tail $tail -1e-300 dt $dt 0] {
  if {![isFiniteNumber $v] || !($v > $lo)} {
    runOneFail "$name must be a finite number > [expr {$lo < 0 ? 0 : $lo}], got '$v'"
  }
}
if {$tail < 0} { runOneFail "tail must be >= 0 s" }
set axles [trainAxles $train]   ;# an unknown train fails here, before anything is built
set v [expr {$speedKmh / 3.6}]
set tmp $outDir.tmp
file delete -force $tmp
file mkdir $tmp

source [file join [file dirname [info script]] .. .. bridge seven_span_model.tcl]
buildSevenSpan 0.6
constraints Transformation; numberer RCM; system UmfPack
set lam [eigen 6]
# the first bending mode is the lowest; f3 the third frequency (the spans' modes cluster)
set f0 [expr {sqrt([lindex $lam 0]) / (2 * acos(-1))}]
set f3 [expr {sqrt([lindex $lam 2]) / (2 * acos(-1))}]
set fcut [expr {max(30.0, 1.5 * $f0, $f3)}]
set zeta 0.01
set w1 [expr {2 * acos(-1) * $f0}]; set w2 [expr {2 * acos(-1) * $fcut}]
rayleigh [expr {2 * $zeta * $w1 * $w2 / ($w1 + $w2)}] 0.0 0.0 [expr {2 * $zeta / ($w1 + $w2)}]

# half of every axle load on each rail
set f [open $tmp/train_half.txt w]
foreach {x P} $axles { puts $f "$x [expr {0.5 * $P}]" }
close $f
set tEnd 0.0
foreach rail [list $leftRail $rightRail] tag {1 2} {
  set tEnd [trainLoad $tag -train $tmp/train_half.txt -speed $v -nodes $rail -dof 3]
}
set tEnd [expr {$tEnd + $tail}]
set nSteps [expr {int(ceil($tEnd / $dt))}]
recorder Node -file $tmp/deck_accel.out -time -precision 10 -node {*}$midNodes -dof 3 accel
recorder Node -file $tmp/deck_disp.out -time -precision 10 -node {*}$midNodes -dof 3 disp
wipeAnalysis
constraints Transformation; numberer RCM; system UmfPack
test NormUnbalance 1.0e-2 10; algorithm Linear; integrator Newmark 0.5 0.25
analysis Transient
set t0 [clock milliseconds]
if {[analyze $nSteps $dt] != 0} { runOneFail "step [expr {int(round([getTime] / $dt)) + 1}] of $nSteps did not converge" }
set wall [expr {([clock milliseconds] - $t0) / 1000.0}]
remove recorders

# per span: the peak of the low-passed acceleration and of the deflection
proc column {rows c} { lmap r $rows {lindex $r $c} }
set fa [open $tmp/deck_accel.out]; set acc [split [string trim [read $fa]] \n]; close $fa
set fd [open $tmp/deck_disp.out]; set dis [split [string trim [read $fd]] \n]; close $fd
if {[llength $acc] != $nSteps} { runOneFail "the record has [llength $acc] of $nSteps steps" }
set peakA {}; set peakU {}
for {set c 1} {$c <= [llength $midNodes]} {incr c} {
  set a [signalLowPass [column $acc $c] $dt $fcut]
  lappend peakA [tcl::mathfunc::max {*}[lmap x $a {expr {abs($x)}}]]
  lappend peakU [tcl::mathfunc::max {*}[lmap x [column $dis $c] {expr {abs($x)}}]]
}
set f [open $tmp/result.tcl w]
puts $f [dict create train $train speedKmh $speedKmh dt $dt steps $nSteps tEnd $tEnd f0 $f0 f3 $f3 fcut $fcut \
    zeta $zeta peakAccel $peakA peakDisp $peakU wall $wall]
close $f
close [open $tmp/done w]
file delete -force $outDir
file rename $tmp $outDir
puts "run_one: $train at [format %g $speedKmh] km/h, $nSteps steps of $dt s, [format %.1f $wall] s; peak deck acceleration [format %.3f [tcl::mathfunc::max {*}$peakA]] m/s² (≤ [format %.1f $fcut] Hz), deflection [format %.3f [expr {1e3 * [tcl::mathfunc::max {*}$peakU]}]] mm"
