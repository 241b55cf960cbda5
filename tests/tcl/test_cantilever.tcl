# Cantilever tip deflection and rotation (3D, both bending planes, axial, torsion)
# against Euler-Bernoulli closed forms; reactions in equilibrium; all systems agree.
source testlib.tcl
set L 10.0; set n 8; set E 2.0e11; set G 8.0e10; set A 0.01; set Iy 2.0e-5; set Iz 1.0e-5; set J 3.0e-5
set P 1000.0; set Q -2000.0; set N 5.0e4; set T 300.0
foreach sys {UmfPack SparseGeneral BandGeneral ProfileSPD BandSPD SparseSPD FullGeneral} {
  wipe
  model BasicBuilder -ndm 3 -ndf 6
  for {set i 0} {$i <= $n} {incr i} { node [expr {$i+1}] [expr {$i*$L/$n}] 0 0 }
  fix 1 1 1 1 1 1 1
  geomTransf Linear 1 0 0 1
  for {set i 1} {$i <= $n} {incr i} { element elasticBeamColumn $i $i [expr {$i+1}] $A $E $G $J $Iy $Iz 1 }
  timeSeries Linear 1
  pattern Plain 1 1 { load [expr {$n+1}] $N $P $Q $T 0 0 }
  constraints Plain; numberer RCM; system $sys
  test NormDispIncr 1e-12 5; algorithm Newton; integrator LoadControl 1.0
  analysis Static
  assertTrue "$sys analyze" {[analyze 1] == 0}
  set tip [expr {$n+1}]
  assertClose "$sys ux" [nodeDisp $tip 1] [expr {$N*$L/($E*$A)}] 1e-9
  assertClose "$sys uy" [nodeDisp $tip 2] [expr {$P*$L**3/(3*$E*$Iz)}] 1e-9
  assertClose "$sys uz" [nodeDisp $tip 3] [expr {$Q*$L**3/(3*$E*$Iy)}] 1e-9
  assertClose "$sys rx" [nodeDisp $tip 4] [expr {$T*$L/($G*$J)}] 1e-9
  assertClose "$sys ry" [nodeDisp $tip 5] [expr {-$Q*$L**2/(2*$E*$Iy)}] 1e-9
  assertClose "$sys rz" [nodeDisp $tip 6] [expr {$P*$L**2/(2*$E*$Iz)}] 1e-9
  reactions
  set R [nodeReaction 1]
  assertClose "$sys Rx" [lindex $R 0] [expr {-$N}] 1e-9
  assertClose "$sys Ry" [lindex $R 1] [expr {-$P}] 1e-9
  assertClose "$sys Rz" [lindex $R 2] [expr {-$Q}] 1e-9
  assertClose "$sys Mz" [lindex $R 5] [expr {-$P*$L}] 1e-9
  assertClose "$sys My" [lindex $R 4] [expr {$Q*$L}] 1e-9
  # basic force of the first element: Mz_I = -P L (docs/commands.md sign example)
  assertClose "$sys basic Mz_I" [lindex [eleResponse 1 basicForce] 1] [expr {-$P*$L}] 1e-9
  set free [nodeReaction 3]
  assertClose "$sys free node reaction" [expr {abs([lindex $free 1])}] 0.0 0 1e-6
}
done
