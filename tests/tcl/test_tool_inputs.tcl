# The command-line tools the README names refuse what they cannot use, with a non-zero exit
# and a message naming the input (build/manchester_a22 used to exit 0 over an empty file, a
# directory or an unknown wheel, and read /dev/zero until memory ran out).
source testlib.tcl
set tool [file join [file dirname [info nameofexecutable]] manchester_a22]
set ref [file normalize ../../examples/benchmarks/manchester_a22/reference_a22.csv]
proc runTool {args} {
  global tool
  set rc [catch {exec $tool {*}$args} msg opts]
  set code [expr {$rc ? [lindex [dict get $opts -errorcode] end] : 0}]
  return [list $code $msg]
}
close [open $::outDir/empty_ref.csv w]
file mkdir $::outDir/ref_dir
set f [open $ref]; set text [read $f]; close $f
set f [open $::outDir/middle_ref.csv w]; puts -nonewline $f [string map {"\nright," "\nmiddle,"} $text]; close $f
foreach {what argv pattern} [list \
    "empty reference" [list $::outDir/empty_ref.csv $::outDir/m.md] "*holds no reference rows*" \
    "a directory" [list $::outDir/ref_dir $::outDir/m.md] "*is not a regular file*" \
    "/dev/zero" [list /dev/zero $::outDir/m.md] "*'/dev/zero' is not a regular file*" \
    "a wheel named middle" [list $::outDir/middle_ref.csv $::outDir/m.md --check] "*wheel 'middle'*expected left or right*" \
    "-check with one dash" [list $ref $::outDir/m.md -check] "*unknown argument '-check'*" \
    "--csv without a path" [list $ref $::outDir/m.md --csv] "*unknown argument '--csv'*"] {
  lassign [runTool {*}$argv] code msg
  assertTrue "$what: non-zero exit ($code)" {$code != 0}
  assertTrue "$what: message ($msg)" {[string match $pattern $msg]}
}
done
