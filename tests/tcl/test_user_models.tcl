# Models written the way users write them that the fast paths or defaults used to stop or
# change (docs/compatibility.md): each case failed before its fix.
source testlib.tcl

# 1. A chain of very stiff beams (EA/L = 2e14, like a rigid-beam axle) moving 5.7 m as a rigid
#    body on soft springs under a Trig series: the residual from the matrices differs from the
#    assembled one by round-off of |K| |U| (0.32 N against forces of ~1e5 N here). The check used
#    to compare that with |K U| (small: the chain hardly strains) and stop the analysis with
#    "not affine"; it now compares with the summed terms' magnitudes.
proc stiffChain {sysOpts} {
  wipe
  model basic -ndm 2 -ndf 3
  for {set i 0} {$i <= 10} {incr i} {
    node [expr {$i + 1}] [expr {1.0 * $i}] 0.0 -mass 1000.0 1000.0 10.0
    node [expr {100 + $i}] [expr {1.0 * $i}] 0.0
    fix [expr {100 + $i}] 1 1 1
  }
  geomTransf Linear 1
  for {set i 1} {$i <= 10} {incr i} { element elasticBeamColumn $i $i [expr {$i + 1}] 1.0e3 2.0e11 0.1 1 }
  uniaxialMaterial Elastic 1 1.0e4
  for {set i 0} {$i <= 10} {incr i} { element zeroLength [expr {100 + $i}] [expr {100 + $i}] [expr {$i + 1}] -mat 1 1 1 -dir 1 2 3 }
  timeSeries Trig 1 0.0 100.0 2.0 -factor 1.0
  pattern Plain 1 1 { load 6 1.0e5 0.0 0.0 }
  constraints Plain; numberer RCM; system UmfPack {*}$sysOpts
  test NormDispIncr 1e-12 10; algorithm Newton; integrator Newmark 0.5 0.25
  analysis Transient
  if {[analyze 400 0.01] != 0} { error "stiff chain: analyze failed" }
  return [list [nodeDisp 6 1] [dict get [analysisStats] incrementalResiduals]]
}
lassign [stiffChain {}] uFast incremental
lassign [stiffChain -fullFactor] uFull
puts "stiff chain: u = $uFast (fast), $uFull (-fullFactor); first residuals from the committed one $incremental"
assertTrue "stiff chain: the shortcut residuals were used and checked" {$incremental > 300}
# The chain's condition (2e14 against 1e7 of the mass term) leaves ~1e-7 between the two paths.
assertClose "stiff chain: fast path = full factorisation" $uFast $uFull 1e-5

# 2. Trig series: OpenSees' formula, zero outside [tStart, tEnd], its phase with -zeroShift.
wipe
model basic -ndm 1 -ndf 1
node 1 0.0; node 2 1.0; fix 1 1
uniaxialMaterial Elastic 1 1.0
element zeroLength 1 1 2 -mat 1 -dir 1
timeSeries Trig 7 0.5 2.5 0.8 -factor 3.0 -phaseShift 0.2 -zeroShift 1.0
pattern Plain 1 7 { load 2 1.0 }
constraints Plain; numberer Plain; system FullGeneral; test NormUnbalance 1e-12 5
algorithm Linear; integrator LoadControl 0.25; analysis Static
set pi [expr {acos(-1)}]
for {set k 1} {$k <= 12} {incr k} {
  analyze 1
  set t [expr {0.25 * $k}]
  set want 0.0
  if {$t >= 0.5 && $t <= 2.5} {
    set phi [expr {0.2 - 0.8 / (2 * $pi) * asin(1.0 / 3.0)}]
    set want [expr {3.0 * sin(2 * $pi * ($t - 0.5) / 0.8 + $phi) + 1.0}]
  }
  assertClose "Trig at t = $t" [nodeDisp 2 1] $want 1e-12 1e-14
}
expectError "Trig zeroShift > factor" {timeSeries Trig 8 0 1 1 -factor 1.0 -zeroShift 2.0} "*timeSeries Trig 8*-zeroShift*NaN*"
expectError "Trig period 0" {timeSeries Trig 9 0 1 0} "*timeSeries Trig 9*period*positive*"

# 3. -datum contact keeps the user's placement: a conical wheelset placed 20 um low (the usual
#    way to start a static stage in contact) and pushed 1 mm sideways in the same static stage.
#    The shift used to be found at the placed pose, which zeroed the 20 um overlap; the static
#    stage then stopped "singular ... not in contact (gap 296 mm)" at a diverging iterate.
proc conicalPush {dz {fixes {1 0 0 0 1 1}}} {
  wipe
  model BasicBuilder -ndm 3 -ndf 6
  foreach side {1 -1} base {1000 2000} {
    set rail {}
    for {set i 0} {$i <= 4} {incr i} {
      node [expr {$base + $i}] [expr {1.0 * $i}] [expr {$side * 0.75}] 0.0
      fix [expr {$base + $i}] 1 1 1 1 1 1
      lappend rail [expr {$base + $i}]
    }
    set rails($side) $rail
  }
  set z [expr {0.45 + $dz}]
  node 100 2.0 0.0 $z -mass 1000 1000 1000 400 60 400
  node 101 2.0 0.75 $z; node 102 2.0 -0.75 $z
  geomTransf Linear 1 0 0 1
  element elasticBeamColumn 1 100 101 0.0314 2.06e11 7.9e10 1.57e-4 7.85e-5 7.85e-5 1
  element elasticBeamColumn 2 100 102 0.0314 2.06e11 7.9e10 1.57e-4 7.85e-5 7.85e-5 1
  element WRI 11 101 -rail {*}$rails(1) -v 20 -side left -wheel conical 0.05 -railProfile circle 0.3 -cant 0 -r0 0.45 -creep kalker
  element WRI 12 102 -rail {*}$rails(-1) -v 20 -side right -wheel conical 0.05 -railProfile circle 0.3 -cant 0 -r0 0.45 -creep kalker
  fix 100 {*}$fixes
  timeSeries Linear 1
  pattern Plain 1 1 { load 100 0 0 -1.0e5 0 0 0; sp 100 2 1.0e-3 }
  constraints Transformation; numberer RCM; system UmfPack
  test NormUnbalance 1e-6 30; algorithm Newton; integrator LoadControl 0.25
  analysis Static
}
conicalPush 0.0
foreach e {11 12} { set nominal($e) [lindex [eleResponse $e datum] 0] }
conicalPush -2.0e-5
foreach e {11 12} {
  lassign [eleResponse $e datum] shift placement
  assertClose "conical: element $e keeps the 20 um overlap" $placement -2e-5 1e-9
  assertClose "conical: element $e shift as at the nominal height" $shift $nominal($e) 1e-9 1e-15
  assertTrue "conical: element $e in contact at the start" {[lindex [eleResponse $e contactForce] 0] > 0}
}
assertTrue "conical wheelset pushed 1 mm in the static stage: analyze" {[analyze 4] == 0}
set N [expr {[lindex [eleResponse 11 globalForce] 2] + [lindex [eleResponse 12 globalForce] 2]}]
assertClose "conical: the wheels carry the axle load" $N 1.0e5 1e-6
assertClose "conical: lateral position" [nodeDisp 100 2] 1.0e-3 1e-12

# 4. A static stage that leaves the wheelset's x and yaw to the contact (the published script's
#    gravity stage holds only the pitch): no creep without rolling, so the system is singular;
#    the error says which element, node and DOFs, and what to do.
conicalPush -2.0e-5 {0 0 0 0 1 0}
expectError "static stage, x and yaw free" {analyze 1} "*singular*element WRI 11: in a static analysis the wheel does not roll*longitudinal displacement (dof 1)*yaw (dof 6) of wheel node 101*fix or prescribe them (sp)*"
# 5. A wheel lifted off by a diverging iterate: the message says it describes that iterate;
#    at the committed state it says so instead.
wipe
model BasicBuilder -ndm 3 -ndf 6
node 1 0.0 0.75 0.0; node 2 1.0 0.75 0.0; fix 1 1 1 1 1 1 1; fix 2 1 1 1 1 1 1
node 10 0.4 0.75 [expr {0.45 + 1.0e-3}]; fix 10 1 1 0 1 1 1
element WRI 1 10 -rail 1 2 -v 0 -side left -wheel conical 0.0 -railProfile circle 0.3 -cant 0 -r0 0.45 -datum nodes
timeSeries Linear 1
pattern Plain 1 1 { load 10 0 0 -1000.0 0 0 0 }
constraints Plain; numberer RCM; system UmfPack; test NormUnbalance 1e-8 10; algorithm Newton
integrator LoadControl 1.0; analysis Static
expectError "gap at the committed state" {analyze 1} "*not in contact with its rail (gap 1 mm)*(at the last committed state)*"
# 10 um into the rail and pulled up by more than the contact holds: the first iterate lifts off.
wipe
model BasicBuilder -ndm 3 -ndf 6
node 1 0.0 0.75 0.0; node 2 1.0 0.75 0.0; fix 1 1 1 1 1 1 1; fix 2 1 1 1 1 1 1
node 10 0.4 0.75 [expr {0.45 - 1.0e-5}]; fix 10 1 1 0 1 1 1
element WRI 1 10 -rail 1 2 -v 0 -side left -wheel conical 0.0 -railProfile circle 0.3 -cant 0 -r0 0.45 -datum nodes
timeSeries Linear 1
pattern Plain 1 1 { load 10 0 0 2.0e4 0 0 0 }
constraints Plain; numberer RCM; system UmfPack; test NormUnbalance 1e-8 10; algorithm Newton
integrator LoadControl 1.0; analysis Static
expectError "gap at an iterate" {analyze 1} "*not in contact with its rail (gap 0.0427 mm)*(at the Newton iterate that was factorised*"

# 6. Rail pads tied to a girder by rigidLink beam, the girder's end nodes (the links' retained
#    nodes) carrying fix, Transformation: the same answer as the pads tied by very stiff beams.
#    (OpenSees 3.8 agrees on this model; on a larger one with rails on the pads it does not:
#    docs/compatibility.md.)
proc padsOnGirder {tie} {
  wipe
  model BasicBuilder -ndm 3 -ndf 6
  geomTransf Linear 1 0 0 1
  geomTransf Linear 9 1 0 0
  for {set i 0} {$i <= 10} {incr i} { node [expr {100 + $i}] [expr {2.0 * $i}] 0.0 -0.4 }
  fix 100 1 1 1 1 0 0; fix 110 0 1 1 1 0 0
  for {set i 0} {$i < 10} {incr i} {
    element elasticBeamColumn [expr {100 + $i}] [expr {100 + $i}] [expr {101 + $i}] 2.5 3.45e10 1.44e10 1.2 1.1 4.0 1
  }
  uniaxialMaterial Elastic 1 1.0e8
  uniaxialMaterial Elastic 2 1.0e9
  uniaxialMaterial Elastic 3 1.0e5
  foreach side {1 -1} base {200 300} {
    for {set i 0} {$i <= 10} {incr i} {
      node [expr {$base + $i}] [expr {2.0 * $i}] [expr {$side * 0.75}] -0.2
      node [expr {$base + 50 + $i}] [expr {2.0 * $i}] [expr {$side * 0.75}] 0.0
      fix [expr {$base + 50 + $i}] 0 0 0 1 1 1
      if {$tie eq "rigidLink"} {
        rigidLink beam [expr {100 + $i}] [expr {$base + $i}]
      } else {
        element elasticBeamColumn [expr {1000 + $base + $i}] [expr {100 + $i}] [expr {$base + $i}] 1.0 2.0e11 8.0e10 1.0 1.0 1.0 9
      }
      element twoNodeLink [expr {$base + $i}] [expr {$base + $i}] [expr {$base + 50 + $i}] -mat 2 2 1 -dir 1 2 3 -orient 0 0 1 1 0 0
    }
  }
  timeSeries Linear 1
  pattern Plain 1 1 { load 253 0 0 -5.0e4 0 0 0; load 353 0 0 -5.0e4 0 0 0; load 258 2.0e3 0 -3.0e4 0 0 0 }
  constraints Transformation; numberer RCM; system UmfPack
  test NormDispIncr 1e-14 10; algorithm Newton; integrator LoadControl 1.0
  analysis Static
  if {[analyze 1] != 0} { error "pads on girder ($tie) failed" }
  return [list [nodeDisp 105 3] [nodeDisp 100 5] [nodeDisp 110 1] [nodeDisp 253 3]]
}
set rl [padsOnGirder rigidLink]
set arms [padsOnGirder arms]
puts "pads on a girder with fixed ends: rigidLink $rl, stiff arms $arms"
foreach a [lrange $rl 0 2] b [lrange $arms 0 2] q {"mid-span uz" "end ry" "end ux"} {
  assertClose "rigidLink on a fixed retained node = stiff arms: $q" $a $b 1e-9
}
# the pad itself moves by the arms' own flexibility too (EA/L of the stiff beams): 1e-4 of it
assertClose "rigidLink on a fixed retained node = stiff arms: pad uz" [lindex $rl 3] [lindex $arms 3] 2e-4
# 7. rigidDiaphragm (compared with OpenSees in tests/corpus/frame3d_rigid_diaphragms.tcl): its
#    bad input is an error naming the argument (OpenSees warns and adds nothing).
wipe
model BasicBuilder -ndm 3 -ndf 6
node 1 0 0 3; node 2 4 0 3; node 3 0 4 3
expectError "rigidDiaphragm perpDirn 4" {rigidDiaphragm 4 1 2 3} "*rigidDiaphragm: perpDirn: expected 1, 2 or 3*got 4*"
expectError "rigidDiaphragm retained in the list" {rigidDiaphragm 3 1 2 1} "*rigidDiaphragm: the retained node 1 is in the constrained node list*"
expectError "rigidDiaphragm no constrained nodes" {rigidDiaphragm 3 1} "*rigidDiaphragm: missing constrained node tags*"
expectError "rigidDiaphragm unknown node" {rigidDiaphragm 3 1 2 9} "*rigidDiaphragm*9*"
done
