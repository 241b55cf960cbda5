# Bad input found by a battery of hostile scripts (issue 11): each used to crash, read outside an
# array or give a silently wrong number; now each is a clear error (or, for OpenSees' aliases,
# works as in OpenSees).
source testlib.tcl
# getTime passed the user's word to snprintf as the format (%s, %n crashed).
foreach f {%s %n %d "%f %f" % %5} {
  expectError "getTime $f" [list getTime $f] "getTime: format '*': expected one floating-point conversion*"
}
assertTrue "getTime %.3f still works" {[getTime %.3f] eq "0.000"}
assertTrue "getTime with text and %%" {[getTime "t=%g%%"] eq "t=0%"}
# Non-finite numbers pass no numeric argument.
expectError "setTime Inf" {setTime Inf} "setTime: time: expected a finite number, got 'Inf'"
expectError "setTime -Inf" {setTime -inf} "setTime: time: expected a finite number*"
model BasicBuilder -ndm 3 -ndf 6
expectError "node at Inf" {node 1 0 Inf 0} "node*expected a finite number*"
node 1 0 0 0; node 2 1 0 0 -mass 1 1 1 1 1 1
fix 1 1 1 1 1 1 1
uniaxialMaterial Elastic 1 1e6
# zeroLength / twoNodeLink -dir outside 1..6 read outside the transformation.
expectError "zeroLength -dir 0" {element zeroLength 5 1 2 -mat 1 -dir 0} "*-dir 0: expected a direction 1..6*"
expectError "zeroLength -dir 7" {element zeroLength 5 1 2 -mat 1 -dir 7} "*-dir 7: expected a direction 1..6*"
expectError "twoNodeLink -dir -1" {element twoNodeLink 5 1 2 -mat 1 -dir -1} "*-dir -1: expected a direction 1..6*"
element zeroLength 5 1 2 -mat 1 1 1 1 1 1 -dir 1 2 3 4 5 6
# recorder Node "eigen k" with k <= 0 read outside the eigenvector matrix.
expectError "eigen 0" {recorder Node -file $::outDir/e.out -node 2 -dof 1 "eigen 0"} "*eigen mode 0: expected a mode number >= 1*"
expectError "eigen -1" {recorder Node -file $::outDir/e.out -node 2 -dof 1 eigen -1} "*eigen mode -1: expected a mode number >= 1*"
# A Node recorder records one response; extra words were silently ignored.
expectError "recorder disp vel" {recorder Node -file $::outDir/dv.out -node 2 -dof 1 disp vel} "*unexpected 'vel' after the response 'disp'*"
# print -file into a missing folder was ignored.
expectError "print -file missing folder" {print -file /nonexistent/dir/p.txt -node 2} "*-file '/nonexistent/dir/p.txt': cannot open the file for writing*"
# timeSeries Series is OpenSees' alias of Path.
timeSeries Series 3 -dt 0.1 -values {0 1 2}
pattern Plain 3 3 { load 2 1 0 0 0 0 0 }
# remove sp of a pattern's sp left its tag in the pattern: the next analyze failed with map::at.
pattern Plain 4 "Linear" { sp 2 2 0.001 }
# Without a pattern tag OpenSees removes only constraints outside patterns (here: nothing, silently).
expectError "remove sp of a pattern's sp without its pattern" {remove sp 2 2} "*node 2 dof 2 has no sp outside load patterns*in pattern 4: give remove sp 2 2 <patternTag>*"
remove sp 2 2 4
constraints Transformation; numberer RCM; system UmfPack; test NormUnbalance 1e-8 10
algorithm Newton; integrator LoadControl 0.1; analysis Static
assertTrue "analyze after remove sp" {[analyze 1] == 0}
assertClose "no prescribed uy left" [nodeDisp 2 2] 0.0 0 1e-15
# A wheel held only by its contact but 1 mm above the rail: the singular-system error says so,
# with every solver kind (KLU and UMFPACK used to return an increment from round-off pivots).
foreach system {UmfPack SparseGeneral BandGeneral FullGeneral} {
  wipe
  model BasicBuilder -ndm 3 -ndf 6
  node 1 0.0 0.75 0.0; node 2 1.0 0.75 0.0
  node 10 0.4 0.75 [expr {0.45 + 1.0e-3}]
  fix 1 1 1 1 1 1 1; fix 2 1 1 1 1 1 1; fix 10 1 1 0 1 1 1
  element WRI 1 10 -rail 1 2 -v 0 -side left -wheel conical 0.0 -railProfile circle 0.3 -cant 0 -datum nodes \
      -r0 0.45 -E 2.06e11 -nu 0.3 -creep none
  timeSeries Linear 1
  pattern Plain 1 1 { load 10 0 0 -1.0e5 0 0 0 }
  constraints Transformation; numberer RCM; system $system
  test NormUnbalance 1e-6 20 0; algorithm Newton; integrator LoadControl 0.25
  analysis Static
  expectError "$system: wheel off the rail" {analyze 1} "*singular*element WRI 1: the wheel is not in contact with its rail (gap 1 mm)*"
}
# Endless or non-regular inputs are refused before reading (they were read until memory ran out).
expectError "Path -filePath /dev/zero" {timeSeries Path 9 -dt 0.1 -filePath /dev/zero} "*'/dev/zero' is not a regular file*"
expectError "profile /dev/zero" {
  element WRI 2 10 -rail 1 2 -v 0 -side left -wheel file /dev/zero -railProfile circle 0.3 -cant 0 -r0 0.45
} "*'/dev/zero' is not a regular file*"
expectError "network /dev/zero" {
  element WRI 2 10 -rail 1 2 -v 0 -side left -wheel conical 0.0 -railProfile circle 0.3 -cant 0 -r0 0.45 -tangent BP -bp /dev/zero
} "*'/dev/zero' is not a regular file*"
# A rigid link from a node to itself was accepted and surfaced later as a constraint cycle.
wipe
model BasicBuilder -ndm 3 -ndf 6
node 1 0 0 0
expectError "rigidLink to itself" {rigidLink beam 1 1} "rigidLink: the retained and constrained nodes are the same"
# Impossible input that used to converge to plausible numbers.
wipe
model BasicBuilder -ndm 3 -ndf 6
expectError "node -mass negative" {node 1 0 0 0 -mass 1 -1 1 1 1 1} "node*-mass values must be >= 0*"
node 1 0.0 0.75 0.0; node 2 1.0 0.75 0.0; node 10 0.4 0.75 0.45
expectError "mass negative" {mass 10 -5 0 0 0 0 0} "mass*mass values must be >= 0*"
expectError "WRI -cant 0.01" {
  element WRI 1 10 -rail 1 2 -v 0 -side left -wheel conical 0.0 -railProfile circle 0.3 -cant 0.01 -r0 0.45
} "*-cant 0.01 is an inclination of 1:0.01*"
expectError "WRI wheel node among the rail nodes" {
  element WRI 1 10 -rail 1 10 2 -v 0 -side left -wheel conical 0.0 -railProfile circle 0.3 -r0 0.45
} "*-rail: the wheel node 10 is also listed as a rail node*"
expectError "WRI -mu 5" {
  element WRI 1 10 -rail 1 2 -v 0 -side left -wheel conical 0.0 -railProfile circle 0.3 -r0 0.45 -mu 5
} "*-mu must be in (0, 1]*"
expectError "WRI -reference with -tangent CTS" {
  element WRI 1 10 -rail 1 2 -v 0 -side left -wheel conical 0.0 -railProfile circle 0.3 -r0 0.45 -tangent CTS -reference perturb
} "*-reference is used with -tangent BP or -tangent auto*"
# A wheel profile in metres read as millimetres (two-column files are mm by default).
set pf [open $::outDir/wheel_in_m.txt w]
for {set i 0} {$i <= 20} {incr i} { puts $pf "[expr {-0.07 + 0.007 * $i}] [expr {0.001 * $i}]" }
close $pf
expectError "profile in the wrong units" {
  element WRI 1 10 -rail 1 2 -v 0 -side left -wheel file $::outDir/wheel_in_m.txt -railProfile circle 0.3 -r0 0.45
} "*is 0.000140 m wide; expected 0.01-0.5 m*"
# An ill-conditioned system factorises without complaint and its answer has no correct digit
# (a 50 000-element cantilever returned a tip deflection 99 % wrong with rc 0): the condition
# estimate now makes it an error; a well-conditioned chain still gives the closed form.
proc cantilever {n system} {
  wipe
  model BasicBuilder -ndm 2 -ndf 3
  set L 10.0
  for {set i 0} {$i <= $n} {incr i} { node [expr {$i + 1}] [expr {$L * $i / $n}] 0 }
  fix 1 1 1 1
  geomTransf Linear 1
  for {set i 1} {$i <= $n} {incr i} { element elasticBeamColumn $i $i [expr {$i + 1}] 0.01 2e11 1e-5 1 }
  timeSeries Linear 1
  pattern Plain 1 1 [list load [expr {$n + 1}] 0 -1000 0]
  constraints Plain; numberer RCM; system $system; test NormUnbalance 1e-6 10; algorithm Linear
  integrator LoadControl 1.0; analysis Static
  analyze 1
  return [nodeDisp [expr {$n + 1}] 2]
}
foreach system {UmfPack SparseGeneral ProfileSPD} {
  expectError "$system: 30000-element cantilever" {cantilever 30000 $system} "*numerically singular (1-norm condition estimate *"
  assertClose "$system: 200-element cantilever tip" [cantilever 200 $system] [expr {-1000 * 10.0**3 / (3 * 2e11 * 1e-5)}] 1e-6
}
expectError "FullGeneral beyond 20000 equations" {cantilever 7000 FullGeneral} "*equations are too many for a dense matrix*"
# Data files: inf and nan are not numbers here either.
foreach bad {inf nan -inf 1e999} {
  set df [open $::outDir/series_bad.txt w]; puts $df "0 1 $bad 2"; close $df
  expectError "Path file with $bad" {timeSeries Path 77 -dt 0.1 -filePath $::outDir/series_bad.txt} \
      "*expected finite numbers, got '$bad'*"
}
# A solution that overflows fails the step (-3, state kept) instead of raising an error, so a
# script's retry can act.
wipe
model BasicBuilder -ndm 1 -ndf 1
node 1 0; node 2 1 -mass 1.0; fix 1 1
uniaxialMaterial Elastic 1 1e-300
element zeroLength 1 1 2 -mat 1 -dir 1
timeSeries Linear 1 -factor 1e300
pattern Plain 1 1 { load 2 1e300 }
constraints Plain; numberer Plain; system UmfPack; test NormDispIncr 1e-9 5; algorithm Linear
integrator LoadControl 1.0; analysis Static
assertTrue "overflowing solution: the step fails" {[analyze 1] == -3}
assertClose "state kept" [nodeDisp 2 1] 0.0 0 0
done
