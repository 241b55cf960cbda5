# One 3D frame solved with every system name (symmetric and general, banded, profile, sparse,
# full) and both numberers; one output file per combination.
set out [lindex $argv 0]; file mkdir $out
foreach sys {BandGeneral BandSPD ProfileSPD SparseGeneral UmfPack FullGeneral SparseSPD} {
  foreach num {Plain RCM} {
    wipe
    model BasicBuilder -ndm 3 -ndf 6
    set k 1
    foreach x {0.0 6.0} { foreach y {0.0 5.0} {
      node $k $x $y 0.0; fix $k 1 1 1 1 1 1
      node [expr {10 + $k}] $x $y 3.2
      node [expr {20 + $k}] $x $y 6.4
      incr k
    } }
    geomTransf Linear 1 1 0 0
    geomTransf Linear 2 0 0 1
    for {set c 1} {$c <= 4} {incr c} {
      element elasticBeamColumn $c $c [expr {10 + $c}] 0.16 3.0e10 1.25e10 3.6e-3 2.1e-3 2.1e-3 1
      element elasticBeamColumn [expr {10 + $c}] [expr {10 + $c}] [expr {20 + $c}] 0.16 3.0e10 1.25e10 3.6e-3 2.1e-3 2.1e-3 1
    }
    set tag 100
    foreach lvl {10 20} {
      foreach {a b} {1 2 3 4 1 3 2 4} {
        element elasticBeamColumn [incr tag] [expr {$lvl + $a}] [expr {$lvl + $b}] 0.2 3.0e10 1.25e10 4.0e-3 3.0e-3 1.5e-3 2
      }
    }
    pattern Plain 1 Linear { load 21 1.0e4 5.0e3 -2.0e4 0 0 1.0e3; load 14 0 -8.0e3 0 0 0 0 }
    constraints Plain; numberer $num; system $sys
    test NormUnbalance 1e-6 10; algorithm Linear; integrator LoadControl 1.0
    analysis Static
    analyze 1
    set f [open $out/${sys}_$num.out w]
    foreach n {11 14 21 24} { puts $f [nodeDisp $n] }
    close $f
  }
}
