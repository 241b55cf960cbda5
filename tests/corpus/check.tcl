# The differential corpus (docs/compatibility.md): runs one user-style script in wrisees twice,
# with the fast paths (the defaults) and with every `system` given -fullFactor, each in its own
# process, and compares every output file with OpenSees' (tests/corpus/oracle/<name>/, when the
# script has one) and the two runs with each other.
#
#   wrisees check.tcl script.tcl outDir          the test
#   wrisees check.tcl -run fast|full script.tcl outDir   one run (what the test starts)
#
# Tolerance: |a - b| <= 1e-6 * scale, scale = the largest |value| of that column of the oracle
# (of the fast run without one), at least 1e-6 of the largest |value| in the file (so a column
# of round-off zeros is compared against the file's own magnitude). A script whose own
# convergence test fixes its answers less tightly than that declares its tolerance and why in a
# line `# corpus-tolerance: <tol> <reason>` (e.g. NormUnbalance 1e-3 N on a soft lateral mode).

if {[lindex $argv 0] eq "-run"} {
  lassign $argv - mode script out
  if {$mode eq "full"} {
    rename system _corpus_system
    proc system {args} { uplevel 1 [list _corpus_system {*}$args -fullFactor] }
  }
  set argv [list $out]
  set argc 1
  set argv0 $script
  source $script
  exit 0
}

lassign $argv script out
set name [file rootname [file tail $script]]
set oracle [file join [file dirname [file normalize $script]] oracle $name]
file delete -force $out
file mkdir $out
set tol 1e-6
set f [open $script]
foreach line [split [read $f] \n] {
  if {[regexp {^# corpus-tolerance: (\S+)} $line -> t]} { set tol $t }
}
close $f
set exe [info nameofexecutable]
foreach mode {fast full} {
  if {[catch {exec $exe [info script] -run $mode $script [file join $out $mode] 2>@1} msg]} {
    error "FAIL $name ($mode): the script did not run to its end:\n$msg"
  }
}

proc readNumbers {file} {
  set f [open $file]; set data [read $f]; close $f
  set rows {}
  foreach line [split $data \n] { if {[string trim $line] ne ""} { lappend rows [regexp -all -inline {\S+} $line] } }
  return $rows
}

# Compare every file of dir `want` with the one of the same name in `got`.
proc compareDirs {label want got} {
  global tol
  set nFiles 0; set worstRel 0.0
  foreach wf [lsort [glob -nocomplain -directory $want *]] {
    set gf [file join $got [file tail $wf]]
    if {![file exists $gf]} { error "FAIL $label: [file tail $wf] was not written" }
    set a [readNumbers $wf]; set b [readNumbers $gf]
    if {[llength $a] != [llength $b]} {
      error "FAIL $label: [file tail $wf] has [llength $b] lines, expected [llength $a]"
    }
    set colScale {}; set fileScale 0.0
    foreach row $a {
      set c 0
      foreach v $row {
        set v [expr {abs(double($v))}]
        if {$c >= [llength $colScale]} { lappend colScale $v } elseif {$v > [lindex $colScale $c]} { lset colScale $c $v }
        set fileScale [expr {max($fileScale, $v)}]
        incr c
      }
    }
    set line 0
    foreach ra $a rb $b {
      incr line
      if {[llength $ra] != [llength $rb]} {
        error "FAIL $label: [file tail $wf] line $line has [llength $rb] values, expected [llength $ra]"
      }
      set c 0
      foreach x $ra y $rb {
        set scale [expr {max([lindex $colScale $c], 1e-6 * $fileScale)}]
        set d [expr {abs(double($x) - double($y))}]
        if {$scale > 0} { set worstRel [expr {max($worstRel, $d / $scale)}] }
        if {$d > $tol * $scale} {
          error "FAIL $label: [file tail $wf] line $line value [expr {$c + 1}]: $y, expected $x (|diff| $d > $tol x $scale)"
        }
        incr c
      }
    }
    incr nFiles
  }
  if {$nFiles == 0} { error "FAIL $label: no output files in $want" }
  puts stdout [format "%s: %d files, largest deviation %.2e of the column scale (tolerance %g)" $label $nFiles $worstRel $tol]
}

if {[file isdirectory $oracle]} {
  compareDirs "$name fast vs OpenSees" $oracle [file join $out fast]
  compareDirs "$name full vs OpenSees" $oracle [file join $out full]
}
compareDirs "$name fast vs full" [file join $out full] [file join $out fast]
puts stdout "ok: $name"
