# A three-span continuous 2D girder crossed by a four-axle vehicle at 30 m/s, each axle a
# Path series per node (the way the seven-span moving load is usually scripted), lumped
# mass, Rayleigh from two modes; mid-span deflections, accelerations and support reactions.
set out [lindex $argv 0]; file mkdir $out
wipe
model basic -ndm 2 -ndf 3
set spans {20.0 25.0 20.0}; set ne 10
set x 0.0; set n 1; node 1 0.0 0.0; fix 1 1 1 0
set supports {1}
foreach L $spans {
  for {set i 1} {$i <= $ne} {incr i} { incr n; node $n [expr {$x + $L * $i / $ne}] 0.0 }
  set x [expr {$x + $L}]
  fix $n 0 1 0; lappend supports $n
}
geomTransf Linear 1
for {set e 1} {$e < $n} {incr e} { element elasticBeamColumn $e $e [expr {$e + 1}] 4.5 3.45e10 3.2 1 -mass 12000.0 }
set lam [eigen 2]
set w1 [expr {sqrt([lindex $lam 0])}]; set w2 [expr {sqrt([lindex $lam 1])}]
rayleigh [expr {0.02 * 2 * $w1 * $w2 / ($w1 + $w2)}] 0.0 0.0 [expr {0.02 * 2 / ($w1 + $w2)}]
set v 30.0; set axles {0.0 2.5 15.0 17.5}; set P 1.5e5
set tag 10
foreach a $axles {
  for {set k 1} {$k <= $n} {incr k} {
    set xk [nodeCoord $k 1]
    set dxl [expr {$k > 1 ? $xk - [nodeCoord [expr {$k - 1}] 1] : 0.0}]
    set dxr [expr {$k < $n ? [nodeCoord [expr {$k + 1}] 1] - $xk : 0.0}]
    set ts {}; set vs {}
    if {$k > 1} { lappend ts [expr {($xk - $dxl + $a) / $v}]; lappend vs 0.0 }
    lappend ts [expr {($xk + $a) / $v}]; lappend vs 1.0
    if {$k < $n} { lappend ts [expr {($xk + $dxr + $a) / $v}]; lappend vs 0.0 }
    incr tag
    timeSeries Path $tag -time $ts -values $vs -factor [expr {-$P}]
    pattern Plain $tag $tag { load $k 0.0 1.0 0.0 }
  }
}
set mids {6 18 27}
recorder Node -file $out/mid_disp.out -time -precision 12 -node {*}$mids -dof 2 disp
recorder Node -file $out/mid_accel.out -time -precision 12 -node {*}$mids -dof 2 accel
recorder Node -file $out/support_reaction.out -time -precision 12 -node {*}$supports -dof 2 reaction
constraints Plain; numberer RCM; system UmfPack
test NormDispIncr 1e-12 10; algorithm Linear; integrator Newmark 0.5 0.25
analysis Transient
set tEnd [expr {(65.0 + 17.5) / $v + 0.5}]
if {[analyze [expr {int($tEnd / 0.005)}] 0.005] != 0} { error "failed" }
