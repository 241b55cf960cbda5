# Simply supported beam: eigen with lumped and consistent mass against the closed form
# f_k = k^2 pi/(2 L^2) sqrt(EI/m); the consistent mass converges from above, the lumped
# from below (both within 0.5 % for the first three modes on 40 elements).
source testlib.tcl
set L 20.0; set n 40; set E 3.0e10; set A 1.0; set Iz 0.5; set Iy 0.1; set rho 2500.0
set pi [expr {acos(-1)}]
foreach massType {lumped consistent} {
  wipe
  model BasicBuilder -ndm 3 -ndf 6
  for {set i 0} {$i <= $n} {incr i} { node [expr {$i+1}] [expr {$i*$L/$n}] 0 0 }
  fix 1 1 1 1 1 0 0
  fix [expr {$n+1}] 0 1 1 1 0 0
  fixY 0.0 0 1 0 0 0 1   ;# keep only the x-z plane (lateral modes would interleave)
  geomTransf Linear 1 0 0 1
  set opt [expr {$massType eq "consistent" ? "-cMass" : ""}]
  for {set i 1} {$i <= $n} {incr i} {
    element elasticBeamColumn $i $i [expr {$i+1}] $A $E [expr {$E/2.4}] 1.0 $Iy $Iz 1 -mass $rho {*}$opt
  }
  set lam [eigen 3]
  assertTrue "$massType three modes" {[llength $lam] == 3}
  # vertical bending (Iy) is the softest: modes 1..3 are k = 1..3 in the x-z plane
  for {set k 1} {$k <= 3} {incr k} {
    set f [expr {sqrt([lindex $lam [expr {$k-1}]])/(2*$pi)}]
    set fex [expr {$k*$k*$pi/(2*$L*$L)*sqrt($E*$Iy/$rho)}]
    assertClose "$massType mode $k" $f $fex 5e-3
    if {$massType eq "consistent"} { assertTrue "consistent above exact, mode $k" {$f >= $fex} }
    if {$massType eq "lumped"} { assertTrue "lumped below exact, mode $k" {$f <= $fex} }
  }
  # mode shape of mode 1: uz is sin(pi x / L), M-normalised (sum m phi^2 = 1)
  set mid [expr {$n/2+1}]
  set q [expr {$n/4+1}]
  assertClose "$massType mode shape ratio" [expr {[nodeEigenvector $q 1 3]/[nodeEigenvector $mid 1 3]}] [expr {sin($pi/4)}] 2e-3
}
# 2D beam, lumped mass
wipe
model BasicBuilder -ndm 2 -ndf 3
for {set i 0} {$i <= $n} {incr i} { node [expr {$i+1}] [expr {$i*$L/$n}] 0 }
fix 1 1 1 0
fix [expr {$n+1}] 0 1 0
geomTransf Linear 1
for {set i 1} {$i <= $n} {incr i} { element elasticBeamColumn $i $i [expr {$i+1}] $A $E $Iz 1 -mass $rho }
set lam [eigen -genBandArpack 2]
assertClose "2D mode 1" [expr {sqrt([lindex $lam 0])/(2*$pi)}] [expr {$pi/(2*$L*$L)*sqrt($E*$Iz/$rho)}] 5e-3
expectError "too many modes" {eigen 500} "*degrees of freedom carry mass*"
done
