# Reading recorder output in the report scripts: the rows of a file (blank and '#' lines
# skipped), each a list of numbers; an absent file gives no rows (a run that did not happen).
proc readRows {file} {
  set rows {}
  if {![file exists $file]} { return $rows }
  set f [open $file]; set data [read $f]; close $f
  # an unterminated last line is a fragment cut by SIGKILL (docs/commands.md, Durability)
  if {[string index $data end] ne "\n"} { set data [string range $data 0 [string last "\n" $data]] }
  foreach line [split $data \n] {
    if {[string trim $line] ne "" && [string index $line 0] ne "#"} { lappend rows $line }
  }
  return $rows
}
# Largest |a - b| of column c over rows paired in order, and the range (max - min) of a's
# column: {worst range}.
proc rangeDiff {a b c} {
  set lo Inf; set hi -Inf; set worst 0.0
  foreach ra $a rb $b {
    set x [lindex $ra $c]; set y [lindex $rb $c]
    set lo [expr {min($lo, $x)}]; set hi [expr {max($hi, $x)}]
    set worst [expr {max($worst, abs($x - $y))}]
  }
  return [list $worst [expr {$hi - $lo}]]
}
