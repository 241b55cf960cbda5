# Vehicles as data (examples/common/vehicle.tcl, docs/vehicle.md §5): the ML95 file read back,
# bad files refused with the file, field and line named; a train of identical cars without
# couplers on rigid supports has the single car's frequencies, each N times; on the bridge its
# static wheel loads carry its weight.
source testlib.tcl
source [file join .. .. examples common vehicle.tcl]
set ml95 [file normalize [file join .. .. examples vehicles ml95.vehicle]]
set v [readVehicle $ml95]
assertClose "ML95: mass from the file" [vehicleMass $v] 18856.0 1e-12
assertTrue "ML95: the suspension of Table 5" {[dict get $v primaryK] eq {1.24e7 2.06e6 1.28e6} && [dict get $v secondaryC] eq {2.6e4 2.6e4 4.75e4}}

# bad files: each a copy of the ML95 file with one line changed
set lines [split [string trim [read [set h [open $ml95]]]] \n]; close $h
proc variant {name edit} {
  global lines outDir
  set out {}
  foreach l $lines { lappend out [apply [list {l} $edit] $l] }
  set f [file join $outDir $name.vehicle]
  set h [open $f w]; puts $h [join $out \n]; close $h
  return $f
}
proc lineOf {key} {
  global lines
  set i 0
  foreach l $lines { incr i; if {[string match "$key *" $l]} { return $i } }
}
foreach {what edit pattern} [list \
  "negative mass" {regsub {^carMass +11160.0} $l {carMass -5}} "*bad_1.vehicle line [lineOf carMass]: carMass must be > 0, got -5*" \
  "not finite" {regsub {^r0 +0.43} $l {r0 nan}} "*line [lineOf r0]: r0: 'nan' is not a finite number*" \
  "unknown key" {regsub {^hCar } $l {hcar }} "*line [lineOf hCar]: unknown field 'hcar' (expected one of*" \
  "missing field" {expr {[string match "yJournal *" $l] ? "" : $l}} "*bad_4.vehicle: missing field 'yJournal'*" \
  "wrong count" {regsub {^carInertia.*} $l {carInertia 1 2}} "*line [lineOf carInertia]: carInertia needs 3 values, got 2*" \
  "negative damping" {regsub {^primaryC.*} $l {primaryC 1 -2 3}} "*primaryC must be >= 0, got -2*" \
  "unknown layout" {regsub {^layout.*} $l {layout monorail}} "*layout 'monorail' is not one of twoBogieCar*" \
  "unknown plane" {regsub {^layout.*} $l "$l\nplane lateral"} "*plane 'lateral' is not one of 3d, vertical*" \
] k {1 2 3 4 5 6 7 8} {
  set f [variant bad_$k $edit]
  expectError "vehicle file, $what" [list readVehicle $f] $pattern
}
set f [variant bad_dup {expr {[string match "hBogie *" $l] ? "$l\nhBogie 0.5" : $l}}]
expectError "vehicle file, a field twice" [list readVehicle $f] "*line [expr {[lineOf hBogie] + 1}]: hBogie is given twice*"
assertTrue "plane is optional: 3d when not given" {[dict get $v plane] eq "3d"}
# a vertical-plane vehicle is held laterally, in roll and yaw: its static stage needs no lateral sp
set vertical [variant plane_vertical {regsub {^layout.*} $l "$l\nplane vertical"}]
wipe; model BasicBuilder -ndm 3 -ndf 6
set vinfo [buildVehicle $vertical 0 0]
assertTrue "plane vertical: recorded in the vehicle's dict" {[dict get $vinfo plane] eq "vertical"}
# (what it holds: test_vehicle_frequencies.tcl, whose nine modes of each vertical vehicle equal
# the independent assembly without the lateral DOFs, lower lateral modes would come first)
expectError "no such file" {readVehicle /no/such.vehicle} "*cannot read vehicle file '/no/such.vehicle'*"
expectError "override checked" {
  wipe; model BasicBuilder -ndm 3 -ndf 6
  buildVehicle $ml95 0 0 {} {} {} 0 {ySecondary -1}
} "*override: ySecondary must be > 0, got -1*"

# one car and a train of three on rigid supports: the same 18 frequencies, each three times
wipe; model BasicBuilder -ndm 3 -ndf 6
buildVehicle $ml95 0.0 0.0
constraints Transformation
set one [eigen 18]
wipe; model BasicBuilder -ndm 3 -ndf 6
set train [buildTrain [list $ml95 $ml95 $ml95] 0.0 0.0]
constraints Transformation
set three [eigen 54]
for {set i 0} {$i < 18} {incr i} {
  for {set r 0} {$r < 3} {incr r} {
    assertClose "train of 3 on rigid supports, mode [expr {3 * $i + $r + 1}] = the car's mode [expr {$i + 1}]" \
        [lindex $three [expr {3 * $i + $r}]] [lindex $one $i] 1e-9
  }
}
# placement: the leading car first; a car's last axle couplingGap behind the next one's first
set gap [dict get $v couplingGap]
for {set k 1} {$k < 3} {incr k} {
  set ahead [lindex [dict get [lindex $train [expr {$k - 1}]] wsX] end]
  set behind [lindex [dict get [lindex $train $k] wsX] 0]
  assertClose "car $k: $gap m behind the car ahead" [expr {$ahead - $behind}] $gap 1e-12
}
assertClose "the rearmost wheelset at x0" [lindex [dict get [lindex $train end] wsX] end] 0.0 0 1e-12
# the same train as moving loads: the axle rows' positions are buildTrain's, their loads the weight
set rows [trainAxleRows [list $ml95 $ml95 $ml95]]
set wsAll {}
foreach car $train { lappend wsAll {*}[dict get $car wsX] }
foreach r $rows x $wsAll {
  assertClose "moving-load axle at buildTrain's wheelset" [lindex $r 0] [expr {[lindex $wsAll 0] - $x}] 0 1e-12
}
set P 0.0; foreach r $rows { set P [expr {$P + [lindex $r 1]}] }
assertClose "the axle loads sum to the train's weight" $P [expr {3 * [vehicleMass $v] * 9.81}] 1e-12
set f [open $::outDir/ml95x3.train w]; foreach r $rows { puts $f $r }; close $f
assertClose "a train file for trainAxles" [llength [trainAxles $::outDir/ml95x3.train]] 24 0 0
assertTrue "distinct tags" {[dict get [lindex $train 1] car] == 1810000 && [lindex [dict get [lindex $train 2] centres] 0] == 2830100}

# couplers: a 10 kN longitudinal force on the leading car body, two cars on rigid supports —
# without a coupler the second car does not move and the first moves F / (4 k2x) (its four
# secondary springs in x, the primary ones 165x stiffer, pitch held by the vertical springs);
# with a stiff one (1e10 N/m) the two bodies move together, half as far
foreach {what coupler} {none {} stiff {k {1e10 1e10 1e10} c {0 0 0} h 1.0}} {
  wipe; model BasicBuilder -ndm 3 -ndf 6
  set cars [buildTrain [list $ml95 $ml95] 0.0 0.0 {} {} {} $coupler]
  timeSeries Linear 1
  pattern Plain 1 1 { load [dict get [lindex $cars 0] car] 1.0e4 0 0 0 0 0 }
  constraints Transformation; numberer RCM; system UmfPack
  test NormUnbalance 1.0e-6 10; algorithm Linear; integrator LoadControl 1.0
  analysis Static
  assertClose "coupler $what: static" [analyze 1] 0 0 0
  set u1 [nodeDisp [dict get [lindex $cars 0] car] 1]
  set u2 [nodeDisp [dict get [lindex $cars 1] car] 1]
  if {$what eq "none"} {
    assertClose "no coupler: the second car stays" $u2 0.0 0 1e-15
  } else {
    # the coupler's two nodes move together (the bodies' CGs differ by their pitch)
    assertClose "stiff coupler: its two ends move together" \
        [nodeDisp [expr {[dict get [lindex $cars 1] car] + 31}] 1] [nodeDisp [expr {[dict get [lindex $cars 0] car] + 32}] 1] 1e-4
    assertClose "stiff coupler: half the displacement of one car alone" $u1 [expr {0.5 * $uAlone}] 0.05
  }
  if {$what eq "none"} {
    set uAlone $u1
    assertClose "one car: F / (4 k2x)" $u1 [expr {1.0e4 / (4 * 7.5e4)}] 0.10
  }
}
expectError "coupler spec checked" {buildTrain [list $ml95 $ml95] 0 0 {} {} {} {k {1 2} c {0 0 0} h 1}} "*coupler k needs 3 values*"
expectError "coupler stiffness > 0" {wipe; model BasicBuilder -ndm 3 -ndf 6; buildTrain [list $ml95 $ml95] 0 0 {} {} {} {k {1 -2 3} c {0 0 0} h 1}} "*coupler k: '-2' must be a finite number > 0*"

# two cars on the bridge through WRI: the static wheel loads carry the train's weight
source [file join .. .. examples bridge seven_span_model.tcl]
buildSevenSpan 0.6 2
set train [buildTrain [list $ml95 $ml95] 3.0 $zRail [list $leftRail $rightRail] {-v 20 -E 2.06e11 -nu 0.296 -mu 0.3 -creep polach}]
assertClose "two cars: the static stage converges" [vehicleStaticStage $train 1.0e-4 0.0 40] 0 0 0
set sumQ 0.0
foreach car $train { foreach e [dict get $car wri] { set sumQ [expr {$sumQ + [lindex [eleResponse $e globalForce] 2]}] } }
assertClose "two cars: the wheel loads sum to the weight" $sumQ [expr {2 * [vehicleMass $v] * 9.81}] 1e-9

# the train example, two cars for 60 steps: a folder per car in ml95.tcl's form, which the
# safety report reads
set exe [info nameofexecutable]
set d $::outDir/train2
file delete -force $d
set rc [catch {exec $exe [file join .. .. examples vehicle train.tcl] 2 30 CTS 60 $d 2>@1} msg]
set trainMsg $msg
assertTrue "train.tcl: runs ($msg)" {$rc == 0 && [regexp {train \(CTS\): 60 steps} $msg]}
assertTrue "train.tcl: the static loads carry the weight" {[regexp {static wheel loads ([0-9.]+) N, the train's weight ([0-9.]+) N} $msg -> a b] && $a == $b}
foreach k {1 2} {
  set rc [catch {exec $exe [file join .. .. examples vehicle safety_report.tcl] $d/car$k "car $k" 0.5 2>@1} msg]
  assertTrue "train.tcl: car $k's safety report ($msg)" {$rc == 0 && [file exists $d/car$k/safety.md] && ![string match *INCOMPLETE* $msg]}
}
# The example's defaults (docs/vehicle.md §8, since 2026-12-25): ModifiedNewton -reformRatio 0.3,
# 0.01 N, the averaged predictor. The earlier ones (Newton, 0.1 N, extrapolated) are the
# reference for the comparisons below.
assertTrue "train.tcl: the defaults are named" {[string match "*Newmark predictor averaged, algorithm ModifiedNewton -reformRatio 0.3, tolerance 0.01 N*" $trainMsg]}
regexp {train \(CTS\): 60 steps, ([0-9]+) iterations} $trainMsg -> itDefault
proc trainRun {dir opts} {
  global exe
  file delete -force $dir
  set rc [catch {exec $exe [file join .. .. examples vehicle train.tcl] 2 30 CTS 60 $dir "" "" $opts 2>@1} msg]
  assertTrue "train.tcl $opts: runs, no retry ($msg)" {$rc == 0 && [regexp {train \(CTS\): 60 steps, [0-9]+ iterations, [0-9.]+ per step, 0 steps retried} $msg]}
  return $msg
}
set newton {-algorithm Newton -tolerance 0.1}
set dn $::outDir/train2_newton
set msg [trainRun $dn [concat $newton -predictor extrapolated]]
regexp {train \(CTS\): 60 steps, ([0-9]+) iterations} $msg -> itExtrapolated
assertTrue "train.tcl Newton: a formation every iteration" {[regexp {hierarchical formations ([0-9]+)} $msg -> f] && $f == $itExtrapolated + 0}
# OpenSees' kept predictor converges to the same steps (the 0.1 N tolerance: every record
# within 1e-4 of its range; measured 1e-6 to 4e-6) in more iterations
set dk $::outDir/train2_kept
set msg [trainRun $dk [concat $newton -predictor kept]]
regexp {train \(CTS\): 60 steps, ([0-9]+) iterations} $msg -> itKept
assertTrue "the extrapolated predictor takes fewer iterations ($itExtrapolated against $itKept)" {$itExtrapolated < 0.6 * $itKept}
set da $::outDir/train2_averaged
set msg [trainRun $da [concat $newton -predictor averaged]]
regexp {train \(CTS\): 60 steps, ([0-9]+) iterations} $msg -> itAveraged
assertTrue "the averaged predictor takes fewer iterations still ($itAveraged against $itExtrapolated)" {$itAveraged < $itExtrapolated}
proc recordRows {file} {
  set h [open $file]; set rows [split [string trim [read $h]] \n]; close $h
  return $rows
}
# Two runs' records of one file, value columns only (or columns first..last): rows of each, the
# largest difference, the largest magnitude of the second run's values and the span (max − min)
# of the first's.
proc compareRecords {fileA fileB {first 1} {last end}} {
  set a [recordRows $fileA]; set b [recordRows $fileB]
  set diff 0.0; set maxAbs 0.0; set lo Inf; set hi -Inf
  foreach ra $a rb $b {
    foreach x [lrange $ra $first $last] y [lrange $rb $first $last] {
      set diff [expr {max($diff, abs($x - $y))}]; set maxAbs [expr {max($maxAbs, abs($y))}]
      set lo [expr {min($lo, $x)}]; set hi [expr {max($hi, $x)}]
    }
  }
  return [dict create rowsA [llength $a] rowsB [llength $b] diff $diff maxAbs $maxAbs span [expr {$hi - $lo}]]
}
foreach f {wheel_force.out car_disp.out car_accel.out deck_accel.out} {
  foreach other [list $dk $da] {
    set cmp [compareRecords $dn/car1/$f $other/car1/$f]; dict with cmp {}
    assertTrue "predictors: car 1 $f agrees ([file tail $other], $rowsA rows, $diff of $maxAbs)" {$rowsA == 60 && $rowsA == $rowsB && $diff <= 1e-4 * $maxAbs}
  }
}
# -algorithm ModifiedNewton -reformRatio 0 (docs/vehicle.md §8): the tangent formed once a step,
# more iterations, the same tolerance; its records within 1e-3 of their range of Newton's
# (measured here 2e-6 to 5e-5; Newton's own last correction lands ~10× closer to the converged
# steps)
set dm $::outDir/train2_modified
set msg [trainRun $dm {-algorithm ModifiedNewton -reformRatio 0 -tolerance 0.1 -predictor extrapolated}]
regexp {train \(CTS\): 60 steps, ([0-9]+) iterations} $msg -> itModified
assertTrue "train.tcl -algorithm ModifiedNewton: named" {[string match "*algorithm ModifiedNewton, tolerance 0.1 N*" $msg]}
assertTrue "ModifiedNewton: one formation a step ($msg)" {[regexp {hierarchical formations ([0-9]+)} $msg -> formations] && $formations == 60}
assertTrue "ModifiedNewton takes more iterations ($itModified against $itExtrapolated)" {$itModified > $itExtrapolated}
foreach f {wheel_force.out car_disp.out car_accel.out deck_accel.out} {
  set cmp [compareRecords $dn/car1/$f $dm/car1/$f]; dict with cmp {}
  assertTrue "algorithms: car 1 $f agrees ($rowsA rows, $diff of $span)" {$rowsA == 60 && $rowsA == $rowsB && $diff <= 1e-3 * $span}
}
# The default's re-formations: more than one formation a step only where an iteration contracts
# by less than 0.3 (none or few in these 60 steps at 30 m/s)
assertTrue "default: about one formation a step ($trainMsg)" {[regexp {hierarchical formations ([0-9]+)} $trainMsg -> f] && $f >= 60 && $f < 90}
# -tolerance (the NormUnbalance norm that ends a step): against a run converged to 1e-4 N,
# ModifiedNewton at 0.01 N lands closer than at 0.1 N, and closer than Newton at 0.1 N, and so
# does the default (docs/vehicle.md §8: the eight cars over 1100 steps, 2-4x closer in every record)
set dr $::outDir/train2_reference
set dt2 $::outDir/train2_modified_tight
foreach {dir opts} [list $dr {-algorithm Newton -tolerance 1e-4} $dt2 {-algorithm ModifiedNewton -reformRatio 0 -tolerance 0.01 -predictor extrapolated}] {
  set msg [trainRun $dir $opts]
  assertTrue "train.tcl $opts: the tolerance is named" {[string match "*tolerance [lindex $opts end-2] N*" $msg] || [string match "*tolerance [lindex $opts end] N*" $msg]}
}
foreach f {wheel_force.out deck_accel.out car_accel.out} {
  set off {}
  foreach dir [list $dn $dm $dt2 $d] { set cmp [compareRecords $dr/car1/$f $dir/car1/$f]; lappend off [dict get $cmp diff] }
  lassign $off offNewton offModified offTight offDefault
  assertTrue "tolerance: car 1 $f, ModifiedNewton at 0.01 N closer to the converged run than at 0.1 N ($offTight against $offModified)" {$offTight < $offModified}
  assertTrue "tolerance: car 1 $f, ModifiedNewton at 0.01 N at least as close as Newton at 0.1 N ($offTight against $offNewton)" {$offTight <= $offNewton}
  assertTrue "tolerance: car 1 $f, the default at least as close as Newton at 0.1 N ($offDefault against $offNewton)" {$offDefault <= $offNewton}
}
foreach {opts expected} {
  {-predictor foo} "*-predictor must be kept, extrapolated or averaged, got 'foo'*"
  {-reformRatio 1} "*-reformRatio must be a ratio in ?0, 1) (0: off), got '1'*"
  {-algorithm Newton -reformRatio 0.3} "*-reformRatio is ModifiedNewton's*"
  {-tolerance 0} "*-tolerance must be a positive number of N, got '0'*"
  {-tolerance abc} "*-tolerance must be a positive number of N, got 'abc'*"
  {-algorithm KrylovNewton} "*-algorithm must be Newton or ModifiedNewton, got 'KrylovNewton'*"
  {-pred kept} "*unknown option '-pred' (expected one of -algorithm, -approach, -predictor, -reformRatio, -tolerance)*"
  {-approach 50} "*-approach is for nSteps whole or whole:n (the approach rails' layout), got nSteps '60'*"
  {-predictor} "*options must be option/value pairs*"
  {-predictor kept -predictor kept} "*-predictor is given twice*"
} {
  set rc [catch {exec $exe [file join .. .. examples vehicle train.tcl] 2 30 CTS 60 $dk "" "" $opts 2>@1} msg]
  assertTrue "train.tcl options '$opts' refused ($msg)" {$rc == 1 && [string match $expected $msg]}
}
# a library vehicle of plane vertical (docs/vehicle.md §7) through the same example: two AVE
# S-103 coaches at 50 m/s, no lateral misalignment, every step by Newton alone, a safety report
set d $::outDir/train_ave
file delete -force $d
set rc [catch {exec $exe [file join .. .. examples vehicle train.tcl] 2 50 CTS 60 $d [file join .. .. examples vehicles ave_s103_coach.vehicle] 2>@1} msg]
assertTrue "train.tcl, AVE coaches: runs ($msg)" {$rc == 0 && [regexp {train \(CTS\): 60 steps, [0-9]+ iterations, [0-9.]+ per step, 0 steps retried} $msg]}
assertTrue "train.tcl, AVE coaches: the static loads carry the weight" {[regexp {static wheel loads ([0-9.]+) N, the train's weight ([0-9.]+) N} $msg -> a b] && $a == $b}
set rc [catch {exec $exe [file join .. .. examples vehicle safety_report.tcl] $d/car1 "AVE car 1" 0.5 2>@1} msg]
assertTrue "train.tcl, AVE coaches: the safety report ($msg)" {$rc == 0 && [file exists $d/car1/safety.md] && ![string match *INCOMPLETE* $msg]}
set h [open $d/car1/safety.md]; set report [read $h]; close $h
assertTrue "AVE coaches: Y/Q and the track shift force not assessed (lateral held)" {[regexp -all {not assessed \(lateral held: plane vertical\)} $report] == 8 + 4 + 1}
assertTrue "AVE coaches: the vertical rows keep their verdicts" {[regexp {b_v .*\| pass \(} $report] && [regexp {ΔQ/Q₀ \(unloading\) \| L1 .*\| pass \|} $report]}
# The Manchester benchmark coach on the bridge (issue 32's example; its whole crossing is in
# docs/vehicle.md §7): from the approach onto span 1 (400 steps at 30 m/s: 12 m, the leading
# wheelset 7 m onto the deck), the defaults, a safety report with the vertical verdicts.
set d $::outDir/train_manchester
file delete -force $d
set rc [catch {exec $exe [file join .. .. examples vehicle train.tcl] 1 30 CTS whole:400 $d [file join .. .. examples vehicles manchester1.vehicle] 2>@1} msg]
assertTrue "train.tcl, Manchester coach: runs ($msg)" {$rc == 0 && [regexp {train \(CTS\): 400 steps, [0-9]+ iterations, [0-9.]+ per step, 0 steps retried} $msg]}
assertTrue "train.tcl, Manchester coach: the static loads carry its 44 482 kg" {[regexp {static wheel loads ([0-9.]+) N, the train's weight ([0-9.]+) N} $msg -> a b] && $a == $b && abs($a - 44482.0 * 9.81) < 1e-6 * $a}
set rc [catch {exec $exe [file join .. .. examples vehicle safety_report.tcl] $d/car1 "Manchester coach" 0.5 2>@1} msg]
assertTrue "train.tcl, Manchester coach: the safety report ($msg)" {$rc == 0 && [file exists $d/car1/safety.md] && ![string match *INCOMPLETE* $msg]}
set h [open $d/car1/safety.md]; set report [read $h]; close $h
assertTrue "Manchester coach: the vertical rows keep their verdicts" {[regexp {b_v .*\| pass \(} $report] && [regexp {ΔQ/Q₀ \(unloading\) \| L1 .*\| pass \|} $report]}
# -approach (bench/train_scaling.sh's fixed layout): the approach rails' length of a whole
# crossing. Too short for the train: refused, naming the least length; that length: the
# default's model, record for record; longer: more rail nodes, the same run up to the waves
# the longer rails send back (1e-3 of each record's range).
proc approachRun {dir approach} {
  global exe
  file delete -force $dir
  set opts [expr {$approach eq "" ? "" : [list -approach $approach]}]
  set rc [catch {exec $exe [file join .. .. examples vehicle train.tcl] 1 30 CTS whole:30 $dir "" "" $opts 2>@1} msg]
  return [list $rc $msg]
}
lassign [approachRun $::outDir/approach_short 1] rc msg
assertTrue "train.tcl -approach 1: refused, naming the least length ($msg)" {$rc == 1 && [regexp {\-approach 1 m does not hold the train: at least ([0-9.]+) m} $msg -> least]}
foreach bad {abc -5 0} {
  lassign [approachRun $::outDir/approach_bad $bad] rc msg
  assertTrue "train.tcl -approach $bad: refused ($msg)" {$rc == 1 && [string match "*-approach must be a positive length in m, got '$bad'*" $msg]}
}
set nodesOf {{msg} {regexp {WRI elements, ([0-9]+) nodes} $msg -> n; return $n}}
lassign [approachRun $::outDir/approach_default ""] rc msgDefault
assertTrue "train.tcl whole:30: runs ($msgDefault)" {$rc == 0 && [string match "*train (CTS): 30 steps*" $msgDefault]}
lassign [approachRun $::outDir/approach_least $least] rc msgLeast
assertTrue "train.tcl -approach $least: runs ($msgLeast)" {$rc == 0 && [string match "*train (CTS): 30 steps*" $msgLeast]}
assertTrue "-approach at the least length: the default's nodes" {[apply $nodesOf $msgLeast] == [apply $nodesOf $msgDefault]}
foreach f {wheel_force.out car_accel.out deck_accel.out} {
  assertTrue "-approach at the least length: car1/$f byte for byte the default's" {[fileBytes $::outDir/approach_least/car1/$f] eq [fileBytes $::outDir/approach_default/car1/$f]}
}
lassign [approachRun $::outDir/approach_long [expr {$least + 30.0}]] rc msgLong
assertTrue "train.tcl -approach +30 m: runs ($msgLong)" {$rc == 0 && [string match "*train (CTS): 30 steps*" $msgLong]}
assertTrue "-approach +30 m: more nodes ([apply $nodesOf $msgLong] against [apply $nodesOf $msgDefault])" {[apply $nodesOf $msgLong] >= [apply $nodesOf $msgDefault] + 4 * 50}
# The default approach ends 3 m behind the trailing wheelset (its axle span + 8 m: the leading
# wheelset starts 5 m before the abutment): the rail's end stiffens and reflects there, so the
# longer approach moves the trailing wheelset's forces most and the leading one's (16 m from
# the end) least — within 1e-3 of their range.
set wfA $::outDir/approach_default/car1/wheel_force.out; set wfB $::outDir/approach_long/car1/wheel_force.out
assertTrue "-approach +30 m: 30 rows each" {[llength [recordRows $wfA]] == 30 && [llength [recordRows $wfB]] == 30}
set lead [compareRecords $wfA $wfB 1 12]; set offLead [dict get $lead diff]; set spanLead [dict get $lead span]
set trail [compareRecords $wfA $wfB 37 48]; set offTrail [dict get $trail diff]
assertTrue "-approach +30 m: the leading wheelset's forces agree ($offLead of $spanLead)" {$offLead <= 1e-3 * $spanLead}
assertTrue "-approach +30 m: the trailing wheelset, near the rail's end, moves more ($offTrail against $offLead)" {$offTrail > $offLead}
set rc [catch {exec $exe [file join .. .. examples vehicle train.tcl] 40 2>@1} msg]
assertTrue "train.tcl: 40 cars refused" {$rc == 1 && [string match "*cars must be an integer in ?1, 16?, got '40'*" $msg]}
done
