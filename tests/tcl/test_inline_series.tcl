# Inline time series in `pattern Plain`: OpenSees 3.8 gives Path a tag of its own inside the
# braces ({Path 7 -time ...}, required there) and lets Linear/Constant/Trig carry one; the
# older tag-less forms stay accepted. Each pair must load the spring exactly alike.
source testlib.tcl
proc springDisp {series t} {
  wipe
  model basic -ndm 1 -ndf 1
  node 1 0; node 2 1; fix 1 1
  uniaxialMaterial Elastic 1 10.0
  element zeroLength 1 1 2 -mat 1 -dir 1
  pattern Plain 1 $series { load 2 1.0 }
  constraints Plain; numberer Plain; system BandGeneral
  test NormUnbalance 1e-12 10; algorithm Newton
  integrator LoadControl $t; analysis Static
  if {[analyze 1] != 0} { error "springDisp: analyze failed for {$series}" }
  return [nodeDisp 2 1]
}
foreach {tagged untagged t want} {
  {Path 7 -time {0 1 2} -values {0 1 4}}  {Path -time {0 1 2} -values {0 1 4}}  1.5 0.25
  {Path 9 -dt 0.5 -values {0 1 2 3}}      {Path -dt 0.5 -values {0 1 2 3}}      0.75 0.15
  {Series 3 -dt 0.5 -values {0 2}}        {Series -dt 0.5 -values {0 2}}        0.25 0.1
  {Linear 4 -factor 3}                    {Linear -factor 3}                    0.5 0.15
  {Constant 2}                            {Constant}                            0.5 0.1
  {Trig 5 0.0 2.0 1.0}                    {Trig 0.0 2.0 1.0}                    0.25 0.1
  {Trig 6 0.0 2.0 1.0 -factor 2}          {Trig 0.0 2.0 1.0 -factor 2}          0.25 0.2
} {
  set a [springDisp $tagged $t]
  assertClose "{$tagged} at t=$t" $a $want 1e-12 1e-15
  assertTrue "{$tagged} equals {$untagged}" {$a == [springDisp $untagged $t]}
}
# The count rule keeps a leading number of Trig/Linear for what it is when there is no tag.
assertClose "{Trig 0.0 2.0 1.0 -phaseShift 0} keeps tStart 0" [springDisp {Trig 0.0 2.0 1.0 -phaseShift 0.0} 0.25] 0.1 1e-12
expectError "inline Path: tag then nothing" {springDisp {Path 7} 1.0} "pattern Plain 1 series: needs -values {...} or -filePath file"
done
