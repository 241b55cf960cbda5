# The wheelset example (the paper's wheelset on the seven-span bridge, 7018 equations, two WRI
# elements) gives the same histories with the low-rank solve as with a full refactorisation
# per iteration (`system SparseGeneral -fullFactor`), and the same Newton iteration counts.
source testlib.tcl
set nSteps 120
set example [file normalize [file join [pwd] .. .. examples wheelset wheelset.tcl]]
set exe [info nameofexecutable]
proc runExample {dir sysOpts} {
  global exe example nSteps
  file delete -force $dir
  set out [exec $exe $example CTS $nSteps $dir 0.6 "" "" $sysOpts 2>@1]
  return $out
}
set outLow [runExample $::outDir/ws_lowrank ""]
set outFull [runExample $::outDir/ws_full -fullFactor]
foreach file {left_wheel_disp.out left_wheel_accel.out contact_left.out contact_right.out creepage_left.out} {
  set a [readRows $::outDir/ws_lowrank/$file]
  set b [readRows $::outDir/ws_full/$file]
  assertTrue "$file: same number of records" {[llength $a] == [llength $b] && [llength $a] >= $nSteps}
  set ncol [llength [lindex $a 0]]
  for {set c 1} {$c < $ncol} {incr c} {
    lassign [columnDiff $a $b $c b] worst scale
    # Contact forces are recorded with 6 significant digits; displacements with 12.
    # Accelerations carry the displacements' round-off times 4/dt^2 = 4e6; the vertical one is
    # small (0.16 m/s^2 peak), so it is held to 1e-8 of its peak, the displacements to 1e-9.
    set tol [expr {[string match contact* $file] || [string match creepage* $file] ? 2e-6 :
                   [string match *accel* $file] ? 1e-8 : 1e-9}]
    assertTrue "$file column $c: max diff $worst of $scale" {$worst <= $tol * $scale + 1e-300}
  }
}
regexp {(\d+) iterations} $outLow -> itLow
regexp {(\d+) iterations} $outFull -> itFull
assertTrue "same Newton iterations ($itLow vs $itFull)" {$itLow == $itFull}
assertTrue "the low-rank run factorised no full matrix" {[string match "*full factorisations 0,*" $outLow]}
assertTrue "the full run formed no low-rank update" {[string match "*low-rank formations 0 *" $outFull]}
done
