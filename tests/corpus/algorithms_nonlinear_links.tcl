# One nonlinear model solved with each algorithm in turn (Newton -initial, ModifiedNewton,
# KrylovNewton, NewtonLineSearch): a 2D frame with a parallel (bilinear elastic + viscous) link
# under a Path load, each algorithm a new analysis from the same committed state.
set out [lindex $argv 0]; file mkdir $out
proc buildModel {} {
  wipe
  model basic -ndm 2 -ndf 3
  node 1 0.0 0.0; node 2 5.0 0.0; fix 1 1 1 1; fix 2 1 1 1
  node 3 0.0 4.0 -mass 2.0e4 2.0e4 0.0; node 4 5.0 4.0 -mass 2.0e4 2.0e4 0.0
  geomTransf PDelta 1; geomTransf Linear 2
  element elasticBeamColumn 1 1 3 0.09 3.0e10 6.75e-4 1
  element elasticBeamColumn 2 2 4 0.09 3.0e10 6.75e-4 1
  element elasticBeamColumn 3 3 4 0.12 3.0e10 1.6e-3 2
  uniaxialMaterial Elastic 1 2.0e6 0.0 6.0e6
  uniaxialMaterial Viscous 2 1.0e5 1.0
  uniaxialMaterial Parallel 3 1 2
  element twoNodeLink 10 1 4 -mat 3 -dir 1
  pattern Plain 1 Linear { load 3 0.0 -3.0e5 0.0; load 4 0.0 -3.0e5 0.0 }
  timeSeries Path 2 -time {0.0 0.1 0.3 0.5 2.0} -values {0.0 1.0 -0.6 0.0 0.0} -factor 5.0e4
  pattern Plain 2 2 { load 3 1.0 0.0 0.0 }
}
foreach name {newton_initial modified krylov linesearch} alg {{Newton -initial} ModifiedNewton KrylovNewton NewtonLineSearch} {
  buildModel
  recorder Node -file $out/$name.out -time -precision 12 -node 3 4 -dof 1 2 disp
  constraints Plain; numberer RCM; system BandGeneral
  test NormDispIncr 1e-9 100; algorithm {*}$alg; integrator Newmark 0.5 0.25
  analysis Transient
  if {[analyze 150 0.005] != 0} { error "$alg failed" }
}
