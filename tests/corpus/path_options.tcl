# Path series options: -dt with -startTime and -prependZero, -useLast, the -time form and
# the Series alias; each drives one spring, the displacement recorded over a static run.
set out [lindex $argv 0]; file mkdir $out
wipe
model basic -ndm 1 -ndf 1
uniaxialMaterial Elastic 1 1000.0
foreach k {1 2 3 4 5} {
  node [expr {10 * $k}] 0.0; fix [expr {10 * $k}] 1
  node [expr {10 * $k + 1}] 1.0
  element zeroLength $k [expr {10 * $k}] [expr {10 * $k + 1}] -mat 1 -dir 1
}
timeSeries Path 1 -dt 0.5 -values {1.0 2.0 0.5 -1.0} -startTime 0.75
timeSeries Path 2 -dt 0.5 -values {1.0 2.0 0.5 -1.0} -prependZero
timeSeries Path 3 -dt 0.5 -values {1.0 2.0 0.5 -1.0} -useLast -factor 2.0
timeSeries Path 4 -time {0.2 0.9 1.4 2.6} -values {0.0 3.0 -2.0 1.0}
timeSeries Series 5 -dt 0.25 -values {0 1 0 -1 0 1}
foreach k {1 2 3 4 5} { pattern Plain $k $k { load [expr {10 * $k + 1}] 1000.0 } }
recorder Node -file $out/springs.out -time -precision 12 -node 11 21 31 41 51 -dof 1 disp
constraints Plain; numberer Plain; system FullGeneral
test NormUnbalance 1e-9 5; algorithm Newton; integrator LoadControl 0.05
analysis Static
analyze 70
