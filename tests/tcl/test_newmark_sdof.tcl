# Single-DOF mass-spring-dashpot under a ramp load: wrisees' Newmark against an
# independent Newmark recurrence (tight) and the exact solution (loose, (w dt)^2 error);
# Rayleigh alphaM on nodal mass and betaK through zeroLength -doRayleigh 1.
source testlib.tcl
set m 100.0; set k 4.0e4; set c 80.0; set P 1000.0; set dt 0.005; set nSteps 400
set g 0.5; set b 0.25

# Newmark recurrence: returns the list of u_n, n = 1..nSteps, for F = P t.
proc recurrence {m c k} {
  global P dt nSteps g b
  set u 0.0; set v 0.0; set a 0.0; set out {}
  set keff [expr {$k + $c*$g/($b*$dt) + $m/($b*$dt*$dt)}]
  for {set i 1} {$i <= $nSteps} {incr i} {
    set F [expr {$P*$i*$dt}]
    set rhs [expr {$F + $m*($u/($b*$dt*$dt) + $v/($b*$dt) + (0.5/$b-1)*$a) \
                   + $c*($g/($b*$dt)*$u + ($g/$b-1)*$v + $dt*(0.5*$g/$b-1)*$a)}]
    set un [expr {$rhs/$keff}]
    set an [expr {($un-$u)/($b*$dt*$dt) - $v/($b*$dt) - (0.5/$b-1)*$a}]
    set v [expr {$v + $dt*((1-$g)*$a + $g*$an)}]
    set u $un; set a $an
    lappend out $u
  }
  return $out
}

proc model1 {mode {predictor kept}} {
  global m k c P
  wipe
  model BasicBuilder -ndm 1 -ndf 1
  node 1 0.0
  node 2 0.0 -mass $m
  fix 1 1
  switch $mode {
    dashpot { uniaxialMaterial Elastic 1 $k $c; element zeroLength 1 1 2 -mat 1 -dir 1 }
    alphaM  { uniaxialMaterial Elastic 1 $k; element zeroLength 1 1 2 -mat 1 -dir 1; rayleigh [expr {$c/$m}] 0 0 0 }
    betaK   { uniaxialMaterial Elastic 1 $k; element zeroLength 1 1 2 -mat 1 -dir 1 -doRayleigh 1; rayleigh 0 [expr {$c/$k}] 0 0 }
    undamped { uniaxialMaterial Elastic 1 $k; element zeroLength 1 1 2 -mat 1 -dir 1 }
  }
  timeSeries Linear 1 -factor $P
  pattern Plain 1 1 { load 2 1.0 }
  constraints Plain; numberer Plain; system BandGeneral
  test NormUnbalance 1e-9 10; algorithm Newton; integrator Newmark 0.5 0.25 -predictor $predictor
  analysis Transient
}

# The predictor (wrisees: -predictor kept, OpenSees', extrapolated, U + dt V, or averaged,
# U + dt V + dt^2 (A_n + A_{n-1}) / 4) only changes where Newton starts: on this linear model
# each gives the recurrence's steps.
foreach predictor {kept extrapolated averaged} {
  foreach mode {dashpot alphaM betaK} {
    model1 $mode $predictor
    set ref [recurrence $m $c $k]
    for {set i 0} {$i < $nSteps} {incr i} {
      analyze 1 $dt
      assertClose "$mode ($predictor) step [expr {$i+1}]" [nodeDisp 2 1] [lindex $ref $i] 1e-9 1e-12
    }
  }
}
expectError "bad predictor" {integrator Newmark 0.5 0.25 -predictor linear} \
    "*-predictor: expected kept (U of the last step, as OpenSees), extrapolated or averaged, got 'linear'*"
# Exact undamped ramp response u = P/k (t - sin(w t)/w); Newmark's period error (w dt)^2/12.
model1 undamped
set w [expr {sqrt($k/$m)}]
set maxErr 0.0
for {set i 1} {$i <= $nSteps} {incr i} {
  analyze 1 $dt
  set t [expr {$i*$dt}]
  set ex [expr {$P/$k*($t - sin($w*$t)/$w)}]
  set maxErr [expr {max($maxErr, abs([nodeDisp 2 1] - $ex))}]
}
assertTrue "undamped vs exact" {$maxErr < 2e-3 * $P/$k * $nSteps*$dt}
assertClose "getTime" [getTime] [expr {$nSteps*$dt}] 1e-12
done
