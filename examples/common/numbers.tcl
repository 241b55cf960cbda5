# Argument checks of the example scripts: a finite number (a NaN, which Tcl's expr refuses to
# compare, and infinities are not).
proc isFiniteNumber {v} {
  if {![string is double -strict $v]} { return 0 }
  if {[catch {expr {abs($v) < Inf}} ok]} { return 0 }
  return $ok
}
