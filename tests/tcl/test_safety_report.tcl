# The safety post-processor (examples/vehicle/safety_report.tcl, docs/safety.md) on a synthetic
# run folder whose signals have closed-form answers: constant Y/Q and forces (sliding means equal
# the values), a wheel unloaded by 30 %, a 4 Hz car-body acceleration of 0.5 m/s² on an exact DFT
# line (Sperling: Wz = 0.896 (A³ F(f)/f)^0.1 with A = 50 cm/s², F = 0.325 f²), and a deck signal
# of 1.0 m/s² at 2 Hz plus 3.0 m/s² at 50 Hz (the 30 Hz low-pass leaves a 1.0 m/s² peak).
source testlib.tcl
set d $::outDir/safety_synthetic
file mkdir $d
set pi [expr {acos(-1)}]
set n 2000; set dt 0.001
set q0 {23000 22000 23000 22000 23000 22000 23000 22000}
set f [open $d/run_info.tcl w]
puts $f [list speed 30.0 mu 0.3 staticLoads $q0 wheels {L1 R1 L2 R2 L3 R3 L4 R4} flangeAngle [expr {70 * $pi / 180}] \
    dt $dt irregularity {} tangent CTS]
close $f
set f [open $d/run_summary.tcl w]; puts $f [list steps $n requested $n failedStep 0]; close $f
foreach name {QP wheel_force car_accel deck_accel} { set h($name) [open $d/$name.out w] }
for {set i 1} {$i <= $n} {incr i} {
  set t [expr {$i * $dt}]
  set row [list $t]
  for {set w 0} {$w < 8} {incr w} {
    set P [lindex $q0 $w]
    if {$w == 3} { set P [expr {0.7 * $P}] }
    lappend row [expr {0.05 * ($w + 1)}] $P
  }
  puts $h(QP) $row
  set row [list $t]
  for {set w 0} {$w < 8} {incr w} { lappend row 0 [expr {$w % 2 ? -1000.0 : -2000.0}] 20000 0 0 0 }
  puts $h(wheel_force) $row
  puts $h(car_accel) "$t 0.0 [expr {0.5 * sin(2 * $pi * 4 * $t)}]"
  puts $h(deck_accel) "$t [expr {sin(2 * $pi * 2 * $t) + 3 * sin(2 * $pi * 50 * $t)}] 0.0"
}
foreach name {QP wheel_force car_accel deck_accel} { close $h($name) }
set report [file normalize [file join [pwd] .. .. examples vehicle safety_report.tcl]]
exec [info nameofexecutable] $report $d synthetic 0 2>@1
set f [open $d/safety.md]; set md [read $f]; close $f
proc cell {md pattern} {
  foreach line [split $md \n] {
    if {[string match $pattern $line]} { return [string trim [lindex [split $line |] 3]] }
  }
  error "FAIL no row matching '$pattern'"
}
assertClose "Y/Q of L1 (constant 0.05)" [lindex [cell $md "| Y/Q, 2 m mean | L1 |*"] 0] 0.05 1e-9
assertClose "Y/Q of R4 (constant 0.40)" [lindex [cell $md "| Y/Q, 2 m mean | R4 |*"] 0] 0.40 1e-9
assertClose "unloading of R2 (30 %)" [lindex [cell $md "| ΔQ/Q₀ (unloading) | R2 |*"] 0] 0.300 1e-9
assertClose "no unloading of L1" [lindex [cell $md "| ΔQ/Q₀ (unloading) | L1 |*"] 0] 0.0 0 1e-9
assertClose "track shift force (2 + 1 kN)" [lindex [cell $md "| track shift force*| wheelset 2 |*"] 0] 3.00 1e-9
set A 50.0; set fq 4.0
set wz [expr {0.896 * ($A ** 3 * 0.325 * $fq * $fq / $fq) ** 0.1}]
assertClose "Sperling Wz vertical, closed form [format %.3f $wz]" [cell $md "| Sperling Wz, vertical |*"] $wz 0 0.006
assertClose "car-body b_v (0.5 m/s² at 4 Hz)" [lindex [cell $md "| car-body vertical acceleration*"] 0] 0.5 0 1e-3
assertClose "deck peak after the 30 Hz low-pass" [lindex [cell $md "| deck vertical acceleration*| span 1 |*"] 0] 1.0 0 2e-3
assertTrue "Y/Q 0.05 passes" {[string match "*| pass |" [lsearch -inline -glob [split $md \n] "| Y/Q, 2 m mean | L1 |*"]]}
# a Y/Q above Nadal fails
set f [open $d/QP.out]; set rows [split [string trim [read $f]] \n]; close $f
set f [open $d/QP.out w]
foreach r $rows { puts $f [lreplace $r 1 1 1.5] }
close $f
exec [info nameofexecutable] $report $d synthetic 0 2>@1
set f [open $d/safety.md]; set md [read $f]; close $f
assertTrue "Y/Q 1.5 > Nadal fails" {[string match "*FAIL*" [lsearch -inline -glob [split $md \n] "| Y/Q, 2 m mean | L1 |*"]]}
# the run-in leaves the first metres out: a 90 % unloading in the first 3 m is not reported
set f [open $d/QP.out]; set rows [split [string trim [read $f]] \n]; close $f
set f [open $d/QP.out w]
foreach r $rows { puts $f [expr {[lindex $r 0] < 0.1 ? [lreplace $r 2 2 2300] : $r}] }
close $f
exec [info nameofexecutable] $report $d synthetic 0 2>@1
set f [open $d/safety.md]; set md [read $f]; close $f
assertClose "unloading inside the run-in, counted without it" [lindex [cell $md "| ΔQ/Q₀ (unloading) | L1 |*"] 0] 0.9 1e-9
exec [info nameofexecutable] $report $d synthetic 5 2>@1
set f [open $d/safety.md]; set md [read $f]; close $f
assertClose "unloading inside a 5 m run-in, left out" [lindex [cell $md "| ΔQ/Q₀ (unloading) | L1 |*"] 0] 0.0 0 1e-9
expectError "not a run folder" {exec [info nameofexecutable] $report $::outDir/no_such_run} "*holds no run_info.tcl*"

# A verdict is never printed for a run that did not finish (issue: a "pass" table for a run that
# died at step 461 or was killed at 409). A copy of the folder, its summary changed each time.
proc variant {name body} {
  global d
  set v $::outDir/safety_$name
  file delete -force $v
  file copy $d $v
  uplevel 1 [list set v $v]
  uplevel 1 $body
  return $v
}
proc runReport {v} {
  global report
  set rc [catch {exec [info nameofexecutable] $report $v synthetic 0 2>@1} msg opts]
  set code [expr {$rc ? [lindex [dict get $opts -errorcode] end] : 0}]
  return [list $code $msg]
}
proc verdicts {md} {
  set out {}
  foreach line [split $md \n] {
    if {[string match "| *" $line] && ![string match "| quantity*" $line] && ![string match "|---*" $line]} {
      lappend out [string trim [lindex [split $line |] end-1]]
    }
  }
  return $out
}
foreach {name summary why} {
  stopped {steps 460 requested 1000 failedStep 461} "*step 461 of 1000 did not converge*"
  short {steps 409 requested 3000 failedStep 0} "*409 of 3000 steps*"
} {
  set v [variant $name { set f [open $v/run_summary.tcl w]; puts $f $summary; close $f }]
  lassign [runReport $v] code msg
  assertClose "$name run: exit status 3" $code 3 0 0
  assertTrue "$name run: says why" {[string match $why $msg]}
  set f [open $v/safety.md]; set md [read $f]; close $f
  assertTrue "$name run: banner in the table's page" {[string match "*INCOMPLETE RUN — no verdict.*" $md]}
  set marks [verdicts $md]
  assertTrue "$name run: rows" {[llength $marks] > 20}
  foreach m $marks { if {$m ne "—"} { assertTrue "$name run: every verdict INCOMPLETE ($m)" {[string match "*INCOMPLETE*" $m]} } }
}
set v [variant killed { file delete $v/run_summary.tcl }]
lassign [runReport $v] code msg
assertClose "killed run (no summary): exit status 3" $code 3 0 0
assertTrue "killed run: says so" {[string match "*no run_summary.tcl*killed*" $msg]}
# A record shorter than the 2 m window: the sliding-mean rows say so, no verdict.
set v [variant shortrec {
  foreach name {QP wheel_force car_accel deck_accel} {
    set f [open $v/$name.out]; set rows [lrange [split [string trim [read $f]] \n] 0 49]; close $f
    set f [open $v/$name.out w]; puts $f [join $rows \n]; close $f
  }
}]
lassign [runReport $v] code msg
set f [open $v/safety.md]; set md [read $f]; close $f
assertTrue "short record: Y/Q row says the record is shorter than the window" {[string match "*INCOMPLETE* (record 1.50 m < the 2 m window)*" [lsearch -inline -glob [split $md \n] "| Y/Q, 2 m mean | L1 |*"]]}
# Files it cannot use: an error naming the file and what is wrong.
foreach {name body pattern} {
  nodeck {set f [open $v/deck_accel.out]; set rows [split [string trim [read $f]] \n]; close $f
          set f [open $v/deck_accel.out w]; foreach r $rows { puts $f [lindex $r 0] }; close $f} "*deck_accel.out has no span columns*"
  emptyinfo {close [open $v/run_info.tcl w]} "*run_info.tcl is empty*"
  truncinfo {set f [open $v/run_info.tcl]; set t [read $f]; close $f
             set f [open $v/run_info.tcl w]; puts -nonewline $f [string range $t 0 40]; close $f} "*run_info.tcl*"
  speed0 {set f [open $v/run_info.tcl]; set t [string trim [read $f]]; close $f
          set f [open $v/run_info.tcl w]; puts $f [dict replace $t speed 0]; close $f} "*run_info.tcl: speed must be a finite number > 0, got '0'*"
  emptyacc {close [open $v/car_accel.out w]} "*car_accel.out has no rows*"
  nanqp {set f [open $v/QP.out]; set rows [split [string trim [read $f]] \n]; close $f
         set f [open $v/QP.out w]; set i 0
         foreach r $rows { incr i; puts $f [expr {$i == 7 ? [lreplace $r 3 3 nan] : $r}] }; close $f} "*QP.out row 7: 'nan' is not a finite number*"
} {
  set v [variant $name $body]
  lassign [runReport $v] code msg
  assertTrue "$name: non-zero exit" {$code != 0}
  assertTrue "$name: message names the file ($msg)" {[string match $pattern $msg]}
}
done
