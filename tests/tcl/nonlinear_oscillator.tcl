# Shared by the predictor and algorithm tests: a single-DOF oscillator of mass m on a linear
# spring k and a viscous damper C |v|^alpha (uniaxialMaterial Viscous), under the load
# amp sin(2 pi t / period), with a banded solver — the model only; the caller sets the test,
# the algorithm, the integrator and the analysis.
proc nonlinearOscillator {m k C alpha period amp} {
  wipe
  model BasicBuilder -ndm 1 -ndf 1
  node 1 0.0
  node 2 0.0 -mass $m
  fix 1 1
  uniaxialMaterial Elastic 1 $k
  uniaxialMaterial Viscous 2 $C $alpha
  uniaxialMaterial Parallel 3 1 2
  element zeroLength 1 1 2 -mat 3 -dir 1
  timeSeries Trig 1 0.0 100.0 $period -factor $amp
  pattern Plain 1 1 { load 2 1.0 }
  constraints Plain; numberer Plain; system BandGeneral
}
