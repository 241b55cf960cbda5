# Reading recorder output in the report scripts: the rows of a file (blank and '#' lines
# skipped), each a list of numbers; an absent file gives no rows (a run that did not happen).
proc readRows {file} {
  set rows {}
  if {![file exists $file]} { return $rows }
  set f [open $file]
  while {[gets $f line] >= 0} { if {[string trim $line] ne "" && [string index $line 0] ne "#"} { lappend rows $line } }
  close $f
  return $rows
}
