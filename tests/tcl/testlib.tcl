# Small assertion helpers for the Tcl regression tests (a failure raises a Tcl error,
# so wrisees exits non-zero and CTest reports the test as failed).
set ::outDir [expr {$argc > 0 ? [lindex $argv 0] : "tcl_out"}]
file mkdir $::outDir
set ::nChecks 0

proc assertClose {what got want {rtol 1e-9} {atol 0.0}} {
  incr ::nChecks
  set err [expr {abs($got - $want)}]
  if {$err > $atol + $rtol * abs($want)} {
    error "FAIL $what: got $got, expected $want (|diff| $err > [expr {$atol + $rtol * abs($want)}])"
  }
}
proc assertTrue {what cond} {
  incr ::nChecks
  if {![uplevel 1 [list expr $cond]]} { error "FAIL $what: condition {$cond} is false" }
}
# The script must fail with a message matching the glob pattern.
proc expectError {what script pattern} {
  incr ::nChecks
  if {[catch {uplevel 1 $script} msg] == 0} { error "FAIL $what: no error raised (result '$msg')" }
  if {![string match $pattern $msg]} { error "FAIL $what: message '$msg' does not match '$pattern'" }
}
proc done {} { puts stdout "ok: $::nChecks checks" }
