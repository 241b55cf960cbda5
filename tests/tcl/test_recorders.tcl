# Recorder files in OpenSees' plain-text format, loadConst/setTime, Path series at the
# last sample, eleResponse of a twoNodeLink, getNodeTags/getEleTags.
source testlib.tcl
wipe
model BasicBuilder -ndm 3 -ndf 6
node 1 0 0 0
node 2 0 0 1.0
fix 1 1 1 1 1 1 1
fix 2 0 0 0 1 1 1
uniaxialMaterial Elastic 1 1000.0
uniaxialMaterial Elastic 2 2000.0
uniaxialMaterial Viscous 3 10.0 1.0
uniaxialMaterial Parallel 4 2 3
element twoNodeLink 1 1 2 -mat 1 1 4 -dir 1 2 3
assertTrue "tags" {[getNodeTags] eq "1 2" && [getEleTags] eq "1"}
timeSeries Path 1 -dt 1.0 -values {0.0 1.0 2.0}
pattern Plain 1 1 { load 2 3.0 5.0 7.0 0 0 0 }
set f $::outDir/rec_disp.out
recorder Node -file $f -time -node 2 -dof 1 3 disp
recorder Element -file $::outDir/rec_force.out -ele 1 basicForce
constraints Plain; numberer Plain; system UmfPack; test NormUnbalance 1e-10 5
algorithm Newton; integrator LoadControl 0.5; analysis Static
analyze 4
# Path -dt: at t = 2.0 (the last sample) the factor is already 0 (OpenSees semantics).
assertClose "load at the last sample" [nodeDisp 2 1] 0.0 0 1e-15
remove recorders
set lines [split [string trim [read [set ch [open $f]]]] \n]; close $ch
assertTrue "4 rows" {[llength $lines] == 4}
assertTrue "row format" {[lindex $lines 0] eq "0.5 0.00075 0.0035"}
# twoNodeLink along z: local x = Z (dir 1 -> uz), y = Y, z = -X (dir 3 -> -ux)
assertTrue "row 2 at t=1" {[lindex $lines 1] eq "1 0.0015 0.007"}
set fl [split [string trim [read [set ch [open $::outDir/rec_force.out]]]] \n]; close $ch
assertTrue "force row" {[lindex $fl 1] eq "7 5 -3"}
# loadConst freezes the factor; setTime moves time without changing frozen loads.
wipeAnalysis
timeSeries Linear 2
pattern Plain 2 2 { load 2 1.0 0 0 0 0 0 }
analysis Static
analyze 1
loadConst -time 0.0
assertClose "time reset" [getTime] 0.0 0 0
assertTrue "getTime format" {[getTime %.3f] eq "0.000"}
pattern Plain 3 2 { load 2 0 1.0 0 0 0 0 }
analyze 1
# Patterns 1 and 2 are frozen at their factors at t = 3 (0 and 3); pattern 3 is live: 1.0.
assertClose "frozen pattern 2" [nodeDisp 2 1] [expr {3.0/2000.0}] 1e-9
assertClose "live pattern 3" [nodeDisp 2 2] [expr {1.0/1000.0}] 1e-9
assertClose "frozen pattern 1" [nodeDisp 2 3] 0.0 0 1e-15
assertTrue "eleResponse force size" {[llength [eleResponse 1 force]] == 12}
assertTrue "unknown response is empty" {[eleResponse 1 nonsense] eq ""}
# The numbers' text at every -precision, with and without -scientific, is C's %.*g / %.*e (Tcl's
# format here): the recorders format with std::to_chars, which is specified as that text.
wipe
model BasicBuilder -ndm 1 -ndf 1
node 1 0.0
node 2 0.0
fix 1 1
uniaxialMaterial Elastic 1 3000.0
element zeroLength 1 1 2 -mat 1 -dir 1
timeSeries Linear 1
pattern Plain 1 1 { load 2 -1.0 }
foreach p {0 1 6 12 17 30 70} {
  recorder Node -file $::outDir/rec_prec_$p.out -precision $p -time -node 2 -dof 1 disp
  recorder Node -file $::outDir/rec_sci_$p.out -precision $p -scientific -time -node 2 -dof 1 disp
}
constraints Plain; numberer Plain; system UmfPack; test NormUnbalance 1e-12 5
algorithm Newton; integrator LoadControl 0.7; analysis Static
analyze 1
remove recorders
set u [nodeDisp 2 1]
foreach p {0 1 6 12 17 30 70} {
  foreach {kind fmt} {prec g sci e} {
    set row [string trim [read [set ch [open $::outDir/rec_${kind}_$p.out]]]]; close $ch
    set expected [format "%.*$fmt %.*$fmt" $p 0.7 $p $u]
    assertTrue "-precision $p ($kind): '$row' is '$expected'" {$row eq $expected}
  }
}
done
