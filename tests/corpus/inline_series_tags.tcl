# Inline time series as OpenSees 3.8 scripts write them: Path with its own tag inside the braces
# (required there), Trig and Linear with an optional tag, on a 3D cantilever under a transient
# (Newmark, Newton). wrisees used to reject the tagged forms (docs/commands.md, `pattern`).
set out [lindex $argv 0]; file mkdir $out
wipe
model BasicBuilder -ndm 3 -ndf 6
for {set i 0} {$i <= 4} {incr i} { node [expr {$i + 1}] [expr {1.0 * $i}] 0.0 0.0 }
fix 1 1 1 1 1 1 1
foreach n {2 3 4 5} { mass $n 200.0 200.0 200.0 1.0 1.0 1.0 }
geomTransf Linear 1 0 0 1
for {set i 1} {$i <= 4} {incr i} {
  element elasticBeamColumn $i $i [expr {$i + 1}] 0.01 2.0e11 8.0e10 2.0e-6 1.0e-6 1.0e-6 1
}
pattern Plain 1 {Path 7 -time {0.0 0.05 0.1 0.2} -values {0.0 1.0 0.5 0.0}} { load 5 0 0 -2000.0 0 0 0 }
pattern Plain 2 {Trig 5 0.0 0.3 0.08} { load 3 0 1500.0 0 0 0 0 }
pattern Plain 3 {Linear 4 -factor 200.0} { load 4 0 0 0 100.0 0 0 }
pattern Plain 4 {Path 9 -dt 0.02 -values {0 1 2 1 0} -factor 300.0} { load 5 0 1.0 0 0 0 0 }
recorder Node -file $out/tip.out -time -precision 12 -node 5 -dof 1 2 3 4 disp
recorder Node -file $out/mid.out -time -precision 12 -node 3 -dof 2 3 accel
constraints Plain; numberer RCM; system UmfPack; test NormDispIncr 1e-12 10
algorithm Newton; integrator Newmark 0.5 0.25; analysis Transient
analyze 250 0.001
