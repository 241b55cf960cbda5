# Recorded results are data: after SIGKILL or SIGTERM mid-run a recorder file holds whole lines,
# at least one per step the process reported committed; a failed write (disk full) is an error
# of analyze; an unwritable path is an error of the recorder command.
source testlib.tcl
set exe [info nameofexecutable]
proc runAndKill {signal file} {
  global exe
  set chan [open [list | $exe recorder_child.tcl $file 2>@1] r]
  set last 0
  while {[gets $chan line] >= 0} {
    if {[string is integer -strict $line]} { set last $line }
    if {$last >= 300} break
  }
  exec kill -$signal [pid $chan]
  catch {close $chan}
  return $last
}
foreach signal {KILL TERM} {
  set file $::outDir/durable_$signal.out
  set reported [runAndKill $signal $file]
  set f [open $file]; set data [read $f]; close $f
  # One write per line is whole against everything but SIGKILL landing inside a write that
  # crosses a 4 KiB page of the file: Linux checks for a fatal signal between pages and stops
  # there (seen once in ~100 runs on a loaded machine). The cut is then exactly on a page
  # boundary and belongs to a step not yet reported; every line before it is whole.
  if {[string index $data end] ne "\n"} {
    assertTrue "$signal: a line is cut only by SIGKILL, on a 4096-byte page boundary ([string length $data] bytes)" \
        {$signal eq "KILL" && [string length $data] % 4096 == 0}
    set data [string range $data 0 [string last "\n" $data]]
  }
  assertTrue "$signal: the file ends with a newline (whole lines)" {[string index $data end] eq "\n"}
  set lines [split [string trimright $data \n] \n]
  assertTrue "$signal: at least the $reported committed steps are in the file ([llength $lines] lines)" {[llength $lines] >= $reported}
  set bad 0
  set k 0
  foreach line $lines {
    incr k
    if {[llength $line] != 2 || abs([lindex $line 0] - 0.001 * $k) > 1e-9} { incr bad }
  }
  assertTrue "$signal: every line has the time and disp of its step" {$bad == 0}
}
# Disk full: the write error stops analyze with a message naming the file.
model BasicBuilder -ndm 1 -ndf 1
node 1 0; node 2 1 -mass 1.0; fix 1 1
uniaxialMaterial Elastic 1 1000.0
element zeroLength 1 1 2 -mat 1 -dir 1
recorder Node -file /dev/full -node 2 -dof 1 disp
constraints Plain; numberer Plain; system FullGeneral; test NormUnbalance 1e-9 10; algorithm Newton
integrator Newmark 0.5 0.25; analysis Transient
expectError "disk full" {analyze 1 0.001} "*recorder: writing '/dev/full' failed: No space left on device*"
remove recorders
expectError "unwritable element recorder path" {recorder Element -file /nonexistent/dir/f.out -ele 1 force} \
    "*cannot open file '/nonexistent/dir/f.out' for writing*"
done
