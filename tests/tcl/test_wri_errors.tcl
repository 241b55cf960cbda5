# element WRI: every option is checked; a wheel that leaves its rail stops the analysis
# with a clear error and the committed state intact.
source testlib.tcl
wipe
model BasicBuilder -ndm 3 -ndf 6
node 1 0.0 0.75 0.0; node 2 1.0 0.75 0.0; node 3 2.0 0.75 0.0
node 10 1.5 0.75 [expr {0.43 - 2e-5}]
expectError "missing -v" {element WRI 1 10 -rail 1 2 3 -side left} "element WRI 1: missing -v V*"
expectError "missing -side" {element WRI 1 10 -rail 1 2 3 -v 10} "element WRI 1: missing -side left|right"
expectError "bad side" {element WRI 1 10 -rail 1 2 3 -v 10 -side up} "*-side: expected left or right, got 'up'"
expectError "one rail node" {element WRI 1 10 -rail 1 -v 10 -side left} "*-rail needs at least two rail node tags*"
expectError "rail order" {element WRI 1 10 -rail 2 1 3 -v 10 -side left} "*rail nodes must be listed in increasing x*"
expectError "unknown rail node" {element WRI 1 10 -rail 1 2 99 -v 10 -side left} "*node 99 does not exist*"
expectError "connect all" {element WRI 1 10 -rail 1 2 3 -v 10 -side left -connect all} "element WRI 1: -connect all is the OpenSees plugin's naive layout*wrisees always assembles only the active segment*"
expectError "connect what" {element WRI 1 10 -rail 1 2 3 -v 10 -side left -connect some} "element WRI 1: -connect: expected window, segments or all, got 'some'"
expectError "window too small" {element WRI 1 10 -rail 1 2 3 -v 10 -side left -connect window -window 2} "element WRI 1: -window must be >= 3 (rail segments: one behind the contact, its own, one ahead)"
expectError "window without the window layout" {element WRI 1 10 -rail 1 2 3 -v 10 -side left -connect segments -window 5} "element WRI 1: -window is used with -connect window"
expectError "bad wheel" {element WRI 1 10 -rail 1 2 3 -v 10 -side left -wheel S1003} "*-wheel: expected S1002, conical tanGamma or file path*"
expectError "bad creep" {element WRI 1 10 -rail 1 2 3 -v 10 -side left -creep fastsim} "*-creep: expected kalker, polach, polach2005, she or none*"
expectError "bad tangent" {element WRI 1 10 -rail 1 2 3 -v 10 -side left -tangent Bayes} "*-tangent: expected CTS, perturb, perturbForward, BP or auto*"
expectError "negative speed" {element WRI 1 10 -rail 1 2 3 -v -1 -side left} "*-v must be >= 0*"
expectError "bad nu" {element WRI 1 10 -rail 1 2 3 -v 10 -side left -nu 0.7} {*-nu must be in ?0, 0.5)*}
expectError "non-numeric r0" {element WRI 1 10 -rail 1 2 3 -v 10 -side left -r0 big} "*-r0: expected a number, got 'big'"
expectError "unknown option" {element WRI 1 10 -rail 1 2 3 -v 10 -side left -foo 1} "*unknown option '-foo'"
set f $::outDir/bad_profile.txt
set ch [open $f w]; puts $ch "0 0\n1 1\n0.5 2\n3 3\n4 4"; close $ch
expectError "non-monotonic file" [list element WRI 1 10 -rail 1 2 3 -v 10 -side left -wheel file $f] "*strictly increasing*"
set ch [open $f w]; puts $ch "0 0\n1 x1"; close $ch
expectError "non-numeric file" [list element WRI 1 10 -rail 1 2 3 -v 10 -side left -wheel file $f] "*is not a number*"
expectError "missing file" {element WRI 1 10 -rail 1 2 3 -v 10 -side left -wheel file /no/such/file} "*cannot open profile file*"
expectError "wheel outside the rail" {
  node 20 5.0 0.75 0.43
  element WRI 2 20 -rail 1 2 3 -v 10 -side left
} "*the wheel's station x = 5* has run past the end of its rail*"

# A wheel running off the end of its rail: analyze raises an error, state kept.
wipe
model BasicBuilder -ndm 3 -ndf 6
node 1 0.0 0.75 0.0; node 2 1.0 0.75 0.0
fix 1 1 1 1 1 1 1; fix 2 1 1 1 1 1 1
node 10 0.5 0.75 [expr {0.43 - 2e-5}] -mass 100 100 100 1 1 1
fix 10 1 1 0 1 1 1
element WRI 1 10 -rail 1 2 -v 10 -side left -wheel conical 0.0 -railProfile circle 0.3 -cant 0 -creep none
timeSeries Constant 1
pattern Plain 1 1 { load 10 0 0 -1000 0 0 0 }
constraints Transformation; system UmfPack; test NormUnbalance 1e-6 20; algorithm Newton
integrator Newmark 0.5 0.25; analysis Transient
assertTrue "within the rail (x = 1.0 at the last node)" {[analyze 5 0.01] == 0}
set u [nodeDisp 10 3]; set t [getTime]
expectError "ran off" {analyze 1 0.01} "analyze: element WRI 1: the wheel's station x = 1.1* has run past the end of its rail (rail nodes from x = 0* to 1*)*"
assertClose "state kept" [nodeDisp 10 3] $u 0 0
assertClose "time kept" [getTime] $t 0 0
done
