# The ML95 vehicle example (examples/vehicle/ml95.tcl) on the seven-span bridge:
# (a) the static wheel loads sum to the vehicle's weight, 18 856 kg x 9.81 (Table 3 and
#     docs/vehicle.md §1, summed here), to 1e-6 relative;
# (b) a short run at 30 m/s with the CTS equals the perturbation-tangent run (the converged
#     steps of two tangents differ by what the 0.1 N tolerance allows: displacements by 1e-6
#     of each history's range, contact forces by 0.1 N) with the same Newton iteration counts;
# (b2) with the extrapolated predictor (docs/fe-core.md §4) the same steps, in fewer iterations;
# (c) bad options are errors before anything is built or analysed;
# (d) a user's own profile point files (-profiles, the published example's four-column layout:
#     here a 1:20 cone and a circular crown, written by the test) run with the rail canted 1:20.
source testlib.tcl
set nSteps 60
set example [file normalize [file join [pwd] .. .. examples vehicle ml95.tcl]]
set exe [info nameofexecutable]
proc runExample {args} {
  global exe example
  return [exec $exe $example {*}$args 2>@1]
}
proc lineMatching {text pattern} {
  foreach line [split $text \n] { if {[string match $pattern $line]} { return $line } }
  error "FAIL no output line matches '$pattern' in:\n$text"
}

set outC [runExample 30 CTS $nSteps $::outDir/ml95_cts]
set outP [runExample 30 perturb $nSteps $::outDir/ml95_perturb]

# (a)
set weight [expr {(11160.0 + 2 * 1982.0 + 4 * 933.0) * 9.81}]
foreach out [list $outC $outP] {
  regexp {sum of wheel loads ([-0-9.e+]+) N, vehicle weight ([-0-9.e+]+) N} \
      [lineMatching $out "*sum of wheel loads*"] -> sumQ w
  assertClose "vehicle weight printed" $w $weight 1e-9
  assertClose "sum of the 8 static wheel loads" $sumQ $weight 1e-6
  set loads [lindex [split [lineMatching $out "*static wheel loads*"] :] end]
  assertTrue "8 static wheel loads" {[llength $loads] == 8}
  # every wheel carries about an eighth of the weight (the 1 mm offset shifts load across)
  foreach q $loads { assertClose "static wheel load $q" $q [expr {$weight / 8}] 0.1 }
}

# (b)
proc iterCount {out} {
  regexp {: (\d+) steps, (\d+) iterations} [lineMatching $out "ml95 (*steps,*"] -> steps its
  return [list $steps $its]
}
lassign [iterCount $outC] sc ic
lassign [iterCount $outP] sp ip
assertTrue "both runs complete ($sc, $sp steps)" {$sc == $nSteps && $sp == $nSteps}
assertTrue "same Newton iterations (CTS $ic, perturb $ip)" {$ic == $ip}
foreach file {wheelset1_left_disp.out car_disp.out bogies_disp.out wheelsets_lateral.out} {
  set a [readRows $::outDir/ml95_cts/$file]
  set b [readRows $::outDir/ml95_perturb/$file]
  assertTrue "$file: $nSteps records in both" {[llength $a] == $nSteps && [llength $b] == $nSteps}
  set ncol [llength [lindex $a 0]]
  for {set c 1} {$c < $ncol} {incr c} {
    lassign [columnDiff $a $b $c] worst scale
    assertTrue "$file column $c: CTS and perturbation histories agree (diff $worst, scale $scale)" \
        {$worst <= 1e-6 * $scale}
  }
}

# QP: per wheel Q/P and P; the lateral force Q = (Q/P) P and P itself within the tolerance
set a [readRows $::outDir/ml95_cts/QP.out]
set b [readRows $::outDir/ml95_perturb/QP.out]
assertTrue "QP.out: $nSteps records in both" {[llength $a] == $nSteps && [llength $b] == $nSteps}
set worstQ 0.0; set worstP 0.0
foreach ra $a rb $b {
  foreach {qa pa} [lrange $ra 1 end] {qb pb} [lrange $rb 1 end] {
    set worstQ [expr {max($worstQ, abs($qa * $pa - $qb * $pb))}]
    set worstP [expr {max($worstP, abs($pa - $pb))}]
  }
}
puts "CTS vs perturbation: largest difference of a lateral wheel force $worstQ N, of a wheel load $worstP N"
assertTrue "lateral wheel forces agree to the 0.1 N tolerance ($worstQ N)" {$worstQ <= 0.1}
assertTrue "wheel loads agree to the 0.1 N tolerance ($worstP N)" {$worstP <= 0.1}

# (b2)
set outX [runExample 30 CTS $nSteps $::outDir/ml95_extrapolated {-predictor extrapolated}]
lassign [iterCount $outX] sx ix
puts "Newton iterations over $nSteps steps: predictor kept $ic, extrapolated $ix"
assertTrue "extrapolated predictor: all steps" {$sx == $nSteps}
assertTrue "extrapolated predictor: at most 60 % of the iterations ($ix against $ic)" {$ix <= 0.6 * $ic}
# Another run's displacements against the paper's protocol (ml95_cts): the same converged
# steps to within the 0.1 N tolerance, 1e-5 of each column's scale
proc sameStepsAsNewton {dir what} {
  foreach file {wheelset1_left_disp.out car_disp.out} {
    set a [readRows $::outDir/ml95_cts/$file]
    set b [readRows $::outDir/$dir/$file]
    set ncol [llength [lindex $a 0]]
    for {set c 1} {$c < $ncol} {incr c} {
      lassign [columnDiff $a $b $c] worst scale
      assertTrue "$file column $c: $what (diff $worst, scale $scale)" {$worst <= 1e-5 * $scale}
    }
  }
}
sameStepsAsNewton ml95_extrapolated "both predictors converge to the same steps"

# (b3) -algorithm / -reformRatio / -tolerance (train.tcl's algorithm on the one vehicle,
# docs/vehicle.md §8): the tangent once a step (and again after a poor contraction) to 0.01 N
# from the averaged predictor — all steps, fewer formations than Newton's (one a step and more
# only where an iteration contracts by less than 0.3), the same steps as the paper's protocol
# to within its 0.1 N (1e-5 of each column's scale, as the predictors above)
set outM [runExample 30 CTS $nSteps $::outDir/ml95_modified {-algorithm ModifiedNewton -reformRatio 0.3 -tolerance 0.01 -predictor averaged}]
lassign [iterCount $outM] sm im
assertTrue "ModifiedNewton: all steps" {$sm == $nSteps}
assertTrue "ModifiedNewton: fewer formations than Newton's ($outM)" \
    {[regexp {low-rank formations ([0-9]+)} $outM -> fm] && $fm >= $nSteps && $fm < $ic}
sameStepsAsNewton ml95_modified "ModifiedNewton at 0.01 N and Newton at 0.1 N agree"

# (c) every error comes before the model is built: no model line in the output
foreach {what args pattern} {
  "speed zero" {0} "*speed must be a number of m/s in \\\[0.05, 150\\\], got '0'*"
  "speed NaN" {NaN} "*speed must be a number of m/s in*got 'NaN'*"
  "speed 1e-300" {1e-300} "*speed must be a number of m/s in*got '1e-300'*"
  "misalignment NaN" {30 CTS 10 x {-misalignment NaN}} "*-misalignment must be a number in*got 'NaN'*"
  "rail element 0.1" {30 CTS 10 x {-railElement 0.1}} "*-railElement must be a number in \\\[0.2, 2.0\\\], got '0.1'*"
  "-cant without -profiles" {30 CTS 10 x {-cant 0.001}} "*-cant applies with -profiles*"
  "-wri contradicting the speed" {30 CTS 10 x {-wri {-v 10}}} "*-wri: -v is set by the speed argument*"
  "-wri contradicting -mu" {30 CTS 10 x {-wri {-mu 0.2}}} "*-wri: -mu is set by -mu*"
  "an option twice" {30 CTS 10 x {-mu 0.3 -mu 0.2}} "*-mu is given twice*"
  "negative speed" {-30} "*speed must be*got '-30'*"
  "unknown tangent" {30 Secant} "*tangent must be CTS, perturb, BP or auto, got 'Secant'*"
  "bad step count" {30 CTS 1.5} "*nSteps must be a positive integer or 'crossing', got '1.5'*"
  "BP without networks" {30 BP 10} "*tangent BP needs -bp prefix*"
  "missing network file" {30 BP 10 x {-bp /nonexistent/net}} "*-bp: network file '/nonexistent/net.left' does not exist*"
  "unknown option" {30 CTS 10 x {-friction 0.3}} "*unknown option '-friction' (expected one of*"
  "odd option list" {30 CTS 10 x {-mu}} "*options must be option/value pairs*"
  "friction out of range" {30 CTS 10 x {-mu 2}} "*-mu must be a number in \\\[0.01, 1.0\\\], got '2'*"
  "missing profile file" {30 CTS 10 x {-profiles {/no/wheel /no/rail}}} "*-profiles: cannot read '/no/wheel'*"
  "run past the bridge" {50 CTS 5000} "*past the bridge end*at most*steps*"
  "-bp with the CTS" {30 CTS 10 x {-bp net}} "*-bp is for tangent BP or auto, not CTS*"
  "bad predictor" {30 CTS 10 x {-predictor linear}} "*-predictor must be kept, extrapolated or averaged, got 'linear'*"
  "bad algorithm" {30 CTS 10 x {-algorithm KrylovNewton}} "*-algorithm must be Newton or ModifiedNewton, got 'KrylovNewton'*"
  "reformRatio with Newton" {30 CTS 10 x {-reformRatio 0.3}} "*-reformRatio is ModifiedNewton's*"
  "reformRatio 1" {30 CTS 10 x {-algorithm ModifiedNewton -reformRatio 1}} "*-reformRatio must be a ratio in \\\[0, 1) (0: off), got '1'*"
  "tolerance zero" {30 CTS 10 x {-tolerance 0}} "*-tolerance must be a positive number of N, got '0'*"
  "ModifiedNewton with auto" {30 auto 10 x {-algorithm ModifiedNewton -bp net}} "*-algorithm ModifiedNewton is for tangent CTS or perturb*"
} {
  incr ::nChecks
  if {[catch {runExample {*}$args} msg] == 0} { error "FAIL $what: no error (output '$msg')" }
  if {![string match $pattern $msg]} { error "FAIL $what: message '$msg' does not match '$pattern'" }
  if {[string match "*static wheel loads*" $msg]} { error "FAIL $what: the analysis ran before the error" }
}
# (d)
proc writePoints {path fn} {
  set f [open $path w]
  set i 0
  for {set k -60} {$k <= 70} {incr k} {
    set y [expr {1e-3 * $k}]
    puts $f "[incr i] $y [$fn $y] 0"
  }
  close $f
}
proc coneFromCentre {y} { expr {-(0.43 - 0.05 * $y)} }
proc crownFromTop {y} { expr {$y > 0.035 || $y < -0.035 ? [crownFromTop [expr {$y > 0 ? 0.035 : -0.035}]] - 10 * (abs($y) - 0.035) : -(0.3 - sqrt(0.09 - $y * $y))} }
writePoints $::outDir/cone20.txt coneFromCentre
set f [open $::outDir/crown.txt w]; set i 0
for {set k -35} {$k <= 35} {incr k} { set y [expr {1e-3 * $k}]; puts $f "[incr i] $y [crownFromTop $y] 0" }
close $f
set outF [runExample 30 CTS 20 $::outDir/ml95_files [list -profiles [list $::outDir/cone20.txt $::outDir/crown.txt]]]
regexp {sum of wheel loads ([-0-9.e+]+) N} [lineMatching $outF "*sum of wheel loads*"] -> sumF
assertClose "point-file profiles: sum of the static wheel loads" $sumF $weight 1e-6
lassign [iterCount $outF] sf itf
assertTrue "point-file profiles: 20 steps" {$sf == 20}
done
