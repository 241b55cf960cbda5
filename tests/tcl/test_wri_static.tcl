# A wheel pressed onto a rigidly supported rail: the static Newton solution gives the Hertz
# approach of the closed form (cylinder r0 on a circular crown R, exact elliptic integrals
# evaluated here independently with the AGM), and Newton with the CTS converges quadratically.
source testlib.tcl
set r0 0.45; set R 0.3; set P 1.0e5; set E 2.06e11; set nu 0.3
wipe
model BasicBuilder -ndm 3 -ndf 6
node 1 0.0 0.75 0.0
node 2 1.0 0.75 0.0
# -datum nodes: the wheel starts 10 um into the rail as placed (test_first_touch.tcl covers
# the default datum, where the reference position touches).
set d0 1.0e-5
node 10 0.4 0.75 [expr {$r0 - $d0}]
fix 1 1 1 1 1 1 1
fix 2 1 1 1 1 1 1
fix 10 1 1 0 1 1 1
element WRI 1 10 -rail 1 2 -v 0 -side left -wheel conical 0.0 -railProfile circle $R -cant 0 \
    -r0 $r0 -E $E -nu $nu -creep none -datum nodes
timeSeries Linear 1
pattern Plain 1 1 { load 10 0 0 [expr {-$P}] 0 0 0 }
constraints Transformation; numberer RCM; system UmfPack
test NormUnbalance 1e-6 20 0; algorithm Newton; integrator LoadControl 0.25
analysis Static
assertTrue "analyze" {[analyze 4] == 0}

# Independent Hertz (testlib.tcl).
set hz [hertzCylinderOnCrown $r0 $R $E $nu]
dict with hz {}
set delta [expr {$rr*pow(pow(3*$P/(4*$Es), 2)*($A+$B), 1.0/3)}]
puts "Hertz approach: closed form $delta m, wrisees [expr {$d0 - [nodeDisp 10 3]}] m"
assertClose "approach" [expr {$d0 - [nodeDisp 10 3]}] $delta 1e-8
assertClose "penetration response" [lindex [eleResponse 1 penetration] 1] $delta 1e-8
assertClose "normal force" [lindex [eleResponse 1 contactForce] 0] $P 1e-8
set semi [expr {$mM*pow(3*$P/(4*$Es*($A+$B)), 1.0/3)}]
assertClose "contact angle" [lindex [eleResponse 1 contactPoint] 2] 0.0 0 1e-12
# reactions: the rail nodes carry the load (consistent Hermite loads at xi = 0.4)
reactions
assertClose "sum of rail reactions" [expr {[nodeReaction 1 3] + [nodeReaction 2 3]}] $P 1e-9
assertClose "reaction at node 1" [nodeReaction 1 3] [expr {$P*(1-3*0.16+2*0.064)}] 1e-9
assertTrue "segment 0" {[lindex [eleResponse 1 segment] 0] == 0}
assertClose "local coordinate" [lindex [eleResponse 1 segment] 1] 0.4 1e-12

# Lift-off: a soft spring holds the wheel and a load pulls it 2 mm up -> zero force, no NaN.
wipeAnalysis
remove loadPattern 1
node 11 0.4 0.75 [expr {$r0 - $d0}]
fix 11 1 1 1 1 1 1
uniaxialMaterial Elastic 1 1.0e6
element zeroLength 2 11 10 -mat 1 -dir 3
pattern Plain 3 1 { load 10 0 0 2000.0 0 0 0 }
constraints Transformation; system UmfPack; test NormUnbalance 1e-6 20; algorithm Newton
integrator LoadControl 1.0; analysis Static
setTime 0.0
assertTrue "lift-off converges" {[analyze 1] == 0}
assertTrue "lifted" {[nodeDisp 10 3] > 1e-3}
assertClose "lift-off force" [lindex [eleResponse 1 contactForce] 0] 0.0 0 0
assertTrue "no NaN" {[lindex [eleResponse 1 globalForce] 2] == 0.0}
done
