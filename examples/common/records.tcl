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
