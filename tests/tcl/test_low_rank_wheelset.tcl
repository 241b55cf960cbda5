# The wheelset example (the paper's wheelset on the seven-span bridge, 7018 equations, two WRI
# elements) gives the same histories with the low-rank solve as with a full refactorisation
# per iteration (`system SparseGeneral -fullFactor`), and the same Newton iteration counts —
# with the CTS (each WRI block on the 9 columns of its force pair, docs/contact-theory.md §4.2:
# capacitance order 18) and with a BP tangent (on its 12-column subspace, order 24); a
# perturbation tangent has neither subspace exactly, so its blocks are taken whole (order 36).
source testlib.tcl
set nSteps 120
set example [file normalize [file join [pwd] .. .. examples wheelset wheelset.tcl]]
set exe [info nameofexecutable]
proc runExample {dir sysOpts {tangent CTS} {steps ""} {extra ""} {options ""}} {
  global exe example nSteps
  if {$steps eq ""} { set steps $nSteps }
  file delete -force $dir
  set out [exec $exe $example $tangent $steps $dir 0.6 $extra $options $sysOpts 2>@1]
  return $out
}
proc compareRuns {what dirA dirB steps} {
  foreach file {left_wheel_disp.out left_wheel_accel.out contact_left.out contact_right.out creepage_left.out} {
    set a [readRows $dirA/$file]
    set b [readRows $dirB/$file]
    assertTrue "$what $file: same number of records" {[llength $a] == [llength $b] && [llength $a] >= $steps}
    set ncol [llength [lindex $a 0]]
    for {set c 1} {$c < $ncol} {incr c} {
      lassign [columnDiff $a $b $c b] worst scale
      # Contact forces are recorded with 6 significant digits; displacements with 12.
      # Accelerations carry the displacements' round-off times 4/dt^2 = 4e6; the vertical one is
      # small (0.16 m/s^2 peak), so it is held to 1e-8 of its peak, the displacements to 1e-9.
      set tol [expr {[string match contact* $file] || [string match creepage* $file] ? 2e-6 :
                     [string match *accel* $file] ? 1e-8 : 1e-9}]
      assertTrue "$what $file column $c: max diff $worst of $scale" {$worst <= $tol * $scale + 1e-300}
    }
  }
}
proc iterations {out} { regexp {(\d+) iterations} $out -> its; return $its }
proc capacitance {out} { regexp {capacitance order (\d+)} $out -> k; return $k }

# CTS, recording the BPTS samples for the network below.
set outLow [runExample $::outDir/ws_lowrank "" CTS "" $::outDir/ws_samples]
set outFull [runExample $::outDir/ws_full -fullFactor]
compareRuns CTS $::outDir/ws_lowrank $::outDir/ws_full $nSteps
assertTrue "same Newton iterations ([iterations $outLow] vs [iterations $outFull])" {[iterations $outLow] == [iterations $outFull]}
assertTrue "the low-rank run factorised no full matrix" {[string match "*full factorisations 0,*" $outLow]}
assertTrue "the full run formed no low-rank update" {[string match "*low-rank formations 0 *" $outFull]}
assertTrue "CTS: blocks on their force-pair columns, capacitance order 2 x 9 ([capacitance $outLow])" {[capacitance $outLow] == 18}

# BP: a small network from those samples (its quality does not matter here, only that the
# two solves of the same tangents agree).
foreach side {left right} {
  wriTrain -samples $::outDir/ws_samples.$side -out $::outDir/ws_net.$side -hidden 8 -groups 12 -maxEpochs 20
}
set bpSteps 40
set bpLow [runExample $::outDir/ws_bp_lowrank "" BP $bpSteps $::outDir/ws_net]
set bpFull [runExample $::outDir/ws_bp_full -fullFactor BP $bpSteps $::outDir/ws_net]
compareRuns BP $::outDir/ws_bp_lowrank $::outDir/ws_bp_full $bpSteps
assertTrue "BP: same Newton iterations ([iterations $bpLow] vs [iterations $bpFull])" {[iterations $bpLow] == [iterations $bpFull]}
assertTrue "BP: blocks on their column subspaces ([capacitance $bpLow])" {[capacitance $bpLow] == 24}

# Perturbation tangent: no exact subspace, blocks whole.
set pOut [runExample $::outDir/ws_perturb "" perturb 5]
assertTrue "perturb: blocks taken whole ([capacitance $pOut])" {[capacitance $pOut] == 36}
done
