# A two-storey shear frame (2D) with a nonlinear viscous damper (F = C |v|^0.4) in a
# twoNodeLink, a Trig ground-force history, Newmark, Newton, UmfPack.
set out [lindex $argv 0]; file mkdir $out
wipe
model basic -ndm 2 -ndf 3
node 1 0.0 0.0; node 2 6.0 0.0; fix 1 1 1 1; fix 2 1 1 1
node 3 0.0 3.5 -mass 4.0e4 4.0e4 0.0; node 4 6.0 3.5 -mass 4.0e4 4.0e4 0.0
node 5 0.0 7.0 -mass 3.0e4 3.0e4 0.0; node 6 6.0 7.0 -mass 3.0e4 3.0e4 0.0
geomTransf Linear 1
element elasticBeamColumn 1 1 3 0.16 3.0e10 2.1e-3 1
element elasticBeamColumn 2 2 4 0.16 3.0e10 2.1e-3 1
element elasticBeamColumn 3 3 5 0.16 3.0e10 2.1e-3 1
element elasticBeamColumn 4 4 6 0.16 3.0e10 2.1e-3 1
element elasticBeamColumn 5 3 4 0.2 3.0e10 4.0e-3 1
element elasticBeamColumn 6 5 6 0.2 3.0e10 4.0e-3 1
uniaxialMaterial Viscous 1 2.0e5 0.4
element twoNodeLink 10 1 4 -mat 1 -dir 1
timeSeries Trig 1 0.0 1.5 0.5 -factor 8.0e4
pattern Plain 1 1 { load 3 1.0 0.0 0.0; load 5 0.8 0.0 0.0 }
recorder Node -file $out/floors.out -time -precision 12 -node 3 5 -dof 1 disp
recorder Element -file $out/damper.out -time -precision 12 -ele 10 basicForce
constraints Plain; numberer RCM; system UmfPack
test NormDispIncr 1e-12 25; algorithm Newton; integrator Newmark 0.5 0.25
analysis Transient
if {[analyze 300 0.005] != 0} { error "failed" }
