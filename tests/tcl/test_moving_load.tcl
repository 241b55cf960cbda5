# A constant force crossing a simply supported beam (per-node hat Path series) against
# the undamped modal-series solution (Fryba): mid-span deflection history within 2 % of
# the peak, and the peak within 1 %.
source testlib.tcl
set L 20.0; set n 40; set E 3.0e10; set A 1.0; set I 0.5; set m 2500.0
set P 1.0e5; set V 40.0; set dt 0.0005
set pi [expr {acos(-1)}]
wipe
model BasicBuilder -ndm 2 -ndf 3
for {set i 0} {$i <= $n} {incr i} { node [expr {$i+1}] [expr {$i*$L/$n}] 0 }
fix 1 1 1 0
fix [expr {$n+1}] 0 1 0
geomTransf Linear 1
for {set i 1} {$i <= $n} {incr i} { element elasticBeamColumn $i $i [expr {$i+1}] $A $E $I 1 -mass $m -cMass }
set le [expr {$L/$n}]
set tau [expr {$le/$V}]
for {set i 0} {$i <= $n} {incr i} {
  set t [expr {$i*$le/$V}]
  pattern Plain [expr {$i+1}] [list Path -time [list [expr {$t-$tau}] $t [expr {$t+$tau}]] -values {0 1 0}] {
    load [expr {$i+1}] 0 [expr {-$P}] 0
  }
}
constraints Plain; numberer RCM; system ProfileSPD
test NormDispIncr 1e-12 4; algorithm Linear; integrator Newmark 0.5 0.25
analysis Transient
set mid [expr {$n/2+1}]
set nSteps [expr {int(round($L/$V/$dt))}]
set EI [expr {$E*$I}]
proc modal {t} {
  global L EI m P V pi
  set u 0.0
  for {set k 1} {$k <= 39} {incr k 2} {
    set w [expr {($k*$pi/$L)**2*sqrt($EI/$m)}]
    set W [expr {$k*$pi*$V/$L}]
    set u [expr {$u + 2*$P/($m*$L)/($w*$w-$W*$W)*(sin($W*$t) - $W/$w*sin($w*$t))*sin($k*$pi/2)}]
  }
  return [expr {-$u}]
}
set peakFE 0.0; set peakEx 0.0; set maxErr 0.0
for {set s 1} {$s <= $nSteps} {incr s} {
  analyze 1 $dt
  set t [expr {$s*$dt}]
  set fe [nodeDisp $mid 2]
  set ex [modal $t]
  set peakFE [expr {min($peakFE, $fe)}]
  set peakEx [expr {min($peakEx, $ex)}]
  set maxErr [expr {max($maxErr, abs($fe-$ex))}]
}
puts "moving load: peak FE $peakFE, modal $peakEx, static [expr {-$P*$L**3/(48*$EI)}], max |diff| $maxErr"
assertClose "peak mid-span deflection" $peakFE $peakEx 1e-2
assertTrue "history within 2% of the peak" {$maxErr < 0.02*abs($peakEx)}
done
