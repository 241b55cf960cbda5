# Bad input gives a Tcl error naming the command and what was expected; a step that does
# not converge returns OpenSees' failure code and leaves the committed state intact.
source testlib.tcl
expectError "no model" {node 1 0 0 0} "node: no model yet*"
model BasicBuilder -ndm 3 -ndf 6
expectError "non-integer tag" {node 1.0 0 0 0} "node: node tag: expected an integer, got '1.0'"
expectError "missing coordinate" {node 1 0 0} "node 1: missing z coordinate*"
expectError "non-numeric coordinate" {node 1 0 abc 0} "node 1: y coordinate: expected a number, got 'abc'"
node 1 0 0 0
node 2 1 0 0
node 3 1 0 0
expectError "duplicate node" {node 1 0 0 0} "*already exists*"
expectError "unknown command" {nodee 5 0 0 0} "invalid command name \"nodee\""
expectError "unknown element" {element fooBeam 1 1 2} "element: unknown element type 'fooBeam'; known types:*twoNodeLink*"
expectError "unknown transf" {element elasticBeamColumn 1 1 2 1 1 1 1 1 1 7} "element elasticBeamColumn 1: geomTransf 7 does not exist"
geomTransf Linear 1 0 0 1
expectError "vecxz parallel" {geomTransf Linear 2 1 0 0; element elasticBeamColumn 9 1 2 1 1 1 1 1 1 2} "*vecxz of geomTransf 2 is parallel*"
expectError "unknown node in element" {element elasticBeamColumn 1 1 99 1 1 1 1 1 1 1} "*node 99 does not exist*"
expectError "zero-length beam" {element elasticBeamColumn 1 2 3 1 1 1 1 1 1 1} "*zero length (nodes 2 and 3 coincide)*"
expectError "wrong count" {element elasticBeamColumn 1 1 2 1 1 1 1 1} "*expected A E G J Iy Iz transfTag*"
expectError "negative area" {element elasticBeamColumn 1 1 2 -1 1 1 1 1 1 1} "*A must be > 0*"
element elasticBeamColumn 1 1 2 0.01 2e11 8e10 1e-5 1e-5 1e-5 1
expectError "duplicate element" {element elasticBeamColumn 1 1 2 0.01 2e11 8e10 1e-5 1e-5 1e-5 1} "*an element with tag 1 already exists*"
expectError "unknown material" {element twoNodeLink 5 2 3 -mat 4 -dir 1} "*uniaxialMaterial 4 does not exist*"
uniaxialMaterial Elastic 4 1e6
expectError "zero-length link without orient" {element twoNodeLink 5 2 3 -mat 4 -dir 1} "*zero length needs -orient*"
expectError "dir count" {element twoNodeLink 5 1 2 -mat 4 -dir 1 2} "*-dir needs one direction per material*"
expectError "3D shearDist" {element twoNodeLink 5 1 2 -mat 4 -dir 2 -shearDist 0.5} "*-shearDist needs two values in 3D*"
expectError "load size" {pattern Plain 1 Linear { load 2 1 2 3 }} "*expected 6 load values, got 3*"
expectError "fix size" {fix 1 1 1 1} "fix: node 1 has 6 DOFs; expected 6 fixity flags, got 3"
expectError "unknown system" {system Foo} "system: unknown system 'Foo'*"
expectError "unknown system option" {system UmfPack -wholeblocks} "system: unknown option '-wholeblocks'; expected -fullFactor, -wholeBlocks, -fullIterations, -denseCapacitance, -lvalueFact f or -piv*"
expectError "test maxIter" {test NormUnbalance 1e-6} "test NormUnbalance: missing maxIter*"
expectError "Path without values" {timeSeries Path 3 -dt 0.1} "timeSeries Path 3: needs -values*"
expectError "Path useless startTime" {timeSeries Path 3 -time {0 1} -values {0 1} -startTime 2} "*apply to the -dt form only*"
expectError "analyze without analysis" {analyze 1} "analyze: no analysis*"

# Singular system: node 2 rotation about x is free in a 3D beam with no torsional support? No:
# leave node 3 unconnected -> a clear error naming the node.
fix 1 1 1 1 1 1 1
constraints Plain; numberer Plain; system UmfPack; test NormUnbalance 1e-8 4
algorithm Newton; integrator LoadControl 1.0; analysis Static
expectError "singular" {analyze 1} "analyze: system UmfPack: the system of equations is singular (node 3 dof 1 has no stiffness)*"
fix 3 1 1 1 1 1 1
# A symmetric solver on a nonsymmetric tangent is refused (a twoNodeLink with P-Delta).
# Non-convergence: an impossible tolerance, -3 returned, committed state kept.
timeSeries Linear 2
pattern Plain 2 2 { load 2 0 1000 0 0 0 0 }
assertTrue "first step converges" {[analyze 1] == 0}
set u1 [nodeDisp 2 2]; set t1 [getTime]
test NormDispIncr 0.0 1   ;# the first correction is never zero
set rc [analyze 1]
assertTrue "failure code -3" {$rc == -3}
assertClose "state kept" [nodeDisp 2 2] $u1 0 0
assertClose "time kept" [getTime] $t1 0 0
test NormUnbalance 1e-6 4
assertTrue "resumes" {[analyze 1] == 0}
assertClose "second step doubles" [nodeDisp 2 2] [expr {2*$u1}] 1e-9
done
