# Isolation bearings: twoNodeLink -doRayleigh and zeroLength -doRayleigh 1 under a deck mass,
# Rayleigh on everything, a Trig load, Newmark; links without -doRayleigh keep no Rayleigh term.
set out [lindex $argv 0]; file mkdir $out
wipe
model basic -ndm 2 -ndf 3
node 1 0.0 0.0; node 2 10.0 0.0; fix 1 1 1 1; fix 2 1 1 1
node 3 0.0 0.5 -mass 5.0e4 5.0e4 0.0; node 4 10.0 0.5 -mass 5.0e4 5.0e4 0.0
node 5 0.0 0.5; node 6 10.0 0.5; fix 5 1 1 1; fix 6 1 1 1
uniaxialMaterial Elastic 1 2.0e6
uniaxialMaterial Elastic 2 1.0e9
uniaxialMaterial Elastic 3 5.0e5 3.0e4
element twoNodeLink 1 1 3 -mat 1 2 -dir 1 2 -doRayleigh
element twoNodeLink 2 2 4 -mat 1 2 -dir 1 2
element zeroLength 3 5 3 -mat 3 -dir 1 -doRayleigh 1
element zeroLength 4 6 4 -mat 3 -dir 1
geomTransf Linear 1
element elasticBeamColumn 5 3 4 0.5 3.0e10 0.08 1 -mass 2000.0
rayleigh 0.3 0.002 0.0 0.0
timeSeries Trig 1 0.0 2.0 0.8 -factor 1.0e5
pattern Plain 1 1 { load 3 1.0 0.0 0.0 }
recorder Node -file $out/deck.out -time -precision 12 -node 3 4 -dof 1 disp
recorder Element -file $out/links.out -time -precision 12 -ele 1 2 basicForce
constraints Plain; numberer RCM; system BandGeneral
test NormDispIncr 1e-12 10; algorithm Newton; integrator Newmark 0.5 0.25
analysis Transient
if {[analyze 400 0.005] != 0} { error "failed" }
