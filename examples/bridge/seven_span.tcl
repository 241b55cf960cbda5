# Seven-span simply supported bridge of Gu et al. (2022), Section 3.1, Tables 1-2.
#
#   wrisees examples/bridge/seven_span.tcl ?nSteps? ?railElementLength? ?outDir? ?algorithm?
#
# nSteps   transient steps (default: the whole crossing of the 4-axle load, ~12.4 s)
# railElementLength   rail element length in m (default 0.6, the fastener spacing)
# outDir   where recorder files go (default results/seven_span)
# algorithm   Newton (default) or Linear
#
# Reading of the paper's data (what each table value is taken to mean here):
#  * Spans: 7 x 32.6 m = 228.2 m, simply supported; 6 piers 8 m high, fixed at the base;
#    both bridge ends sit on rigid abutments (lower bearing nodes fixed).
#  * Table 1 rail beam: A 7.67e-3 m2, Ix (torsion J) 2.104e-6, Iy 3.038e-5 (vertical bending,
#    local y = global Y with vecxz = Z), Iz 5.123e-6 (lateral), E 2.059e11, rho 60.21 kg/m,
#    Poisson 0.3 -> G = E/2.6. This is the 60E1 (UIC60) section; Table 6's E = 20.59e11 and
#    Iz = 5.123e-5 are misprints of these values.
#  * Table 1 girder: A 8.343, J 16.815, Iy 9.0 (vertical), Iz 69.282 (lateral), E 4.4e10,
#    rho 20857.5 kg/m (all girder mass lumped on the girder nodes: lumped beam mass), nu 0.2.
#  * Table 1 pier: A 15.86, J 97.85, Iy 29.24 (bending in x with vecxz = X), Iz 68.61 (in y),
#    E 3.45e10, rho 39650 kg/m, nu 0.2; 4 elements per pier.
#  * Table 2 rail-slab fasteners (twoNodeLink, 0.787 m, vertical): x (longitudinal, local z)
#    k 2e7 N/m c 5e4 Ns/m; y (lateral, local y) k 2e7, c 5e4; z (vertical, local x) k 5e8,
#    c 2e5; one link under every rail node; the rail node over a span joint is shared by the
#    two girder ends and gets half a fastener to each.
#  * Not in the paper: a fastener roll stiffness 5e5 N m/rad (lateral spring x a 0.15 m rail
#    foot squared). Without it the rail rolling about a point (1 - shearDist) * 0.787 m below
#    its node is a zero-stiffness mechanism (no rotational spring in Table 2): the model is
#    singular in OpenSees as well.
#  * Table 2 bearings (twoNodeLink, 0.2 m, vertical), two per girder end at y = +-1.5 m:
#    vertical k 2.78e9 c 2e7 everywhere; fixed end: longitudinal and lateral k 1e12, c 2e7;
#    movable end: longitudinal k 7.65e5 c 5e4, lateral 1e12 / 2e7 (Fig. 7 read as
#    longitudinally movable, laterally guided).
#  * Cross-section (Fig. 6): girder node at the girder centroid (z = 0), track-slab nodes at
#    z = 1.0 m under each rail, rail nodes 0.787 m above them, rails at y = +-0.7525 m
#    (W_r = 1.505 m); bearing top 1.8 m below the centroid; all joined by rigidLink beam.
#  * Load: four 80 kN axles (40 kN per wheel) at 0, 2.5, 17.5 and 20 m behind the first,
#    20 m/s, as moving nodal loads (per-node "hat" Path series = linear interpolation).
#  * Newmark gamma 0.5, beta 0.25, dt 0.001 s; no Rayleigh damping (the links carry damping).

set nSteps      [expr {$argc > 0 ? [lindex $argv 0] : -1}]
set le0         [expr {$argc > 1 ? [lindex $argv 1] : 0.6}]
set outDir      [expr {$argc > 2 ? [lindex $argv 2] : "results/seven_span"}]
set algo        [expr {$argc > 3 ? [lindex $argv 3] : "Newton"}]
file mkdir $outDir

wipe
model BasicBuilder -ndm 3 -ndf 6

set nSpan 7
set Ls 32.6
set nPer [expr {int(round($Ls / $le0))}]
set le [expr {$Ls / $nPer}]
set yr 0.7525
set zSlab 1.0
set zRail [expr {$zSlab + 0.787}]
set zBearTop -1.8
set zBearBot [expr {$zBearTop - 0.2}]
set zPierTop [expr {$zBearBot - 0.5}]
set hPier 8.0
set yBear 1.5

# --- materials (uniaxialMaterial Elastic k c) ---
uniaxialMaterial Elastic 1 2.0e7 5.0e4   ;# fastener x / y
uniaxialMaterial Elastic 2 5.0e8 2.0e5   ;# fastener z
uniaxialMaterial Elastic 3 1.0e7 2.5e4   ;# half fastener x / y (span joints)
uniaxialMaterial Elastic 4 2.5e8 1.0e5   ;# half fastener z
uniaxialMaterial Elastic 5 1.0e12 2.0e7  ;# fixed bearing
uniaxialMaterial Elastic 6 7.65e5 5.0e4  ;# movable bearing (longitudinal)
uniaxialMaterial Elastic 7 2.78e9 2.0e7  ;# vertical bearing
uniaxialMaterial Elastic 8 5.0e5         ;# fastener roll (assumption, see header)
uniaxialMaterial Elastic 9 2.5e5         ;# half fastener roll

geomTransf Linear 1 0 0 1   ;# rails and girders: local y = Y, local z = Z
geomTransf Linear 2 1 0 0   ;# piers: local y = -Y, local z = X

set Er 2.059e11; set Eg 4.4e10; set Ep 3.45e10
set Gr [expr {$Er / 2.6}]; set Gg [expr {$Eg / 2.4}]; set Gp [expr {$Ep / 2.4}]

# --- rails: nodes 10000+i (left, +y) and 20000+i (right, -y) ---
set nRail [expr {$nSpan * $nPer}]
for {set i 0} {$i <= $nRail} {incr i} {
  set x [expr {$i * $le}]
  node [expr {10000 + $i}] $x $yr $zRail
  node [expr {20000 + $i}] $x [expr {-$yr}] $zRail
}
set eleTag 1
for {set i 0} {$i < $nRail} {incr i} {
  foreach base {10000 20000} {
    element elasticBeamColumn $eleTag [expr {$base + $i}] [expr {$base + $i + 1}] \
        7.67e-3 $Er $Gr 2.104e-6 3.038e-5 5.123e-6 1 -mass 60.21
    incr eleTag
  }
}

# --- girders, slab nodes, fasteners ---
set midNodes {}
for {set s 0} {$s < $nSpan} {incr s} {
  for {set j 0} {$j <= $nPer} {incr j} {
    set i [expr {$s * $nPer + $j}]
    set x [expr {$i * $le}]
    set g [expr {100000 + $s * 1000 + $j}]
    node $g $x 0 0
    foreach side {1 2} y [list $yr [expr {-$yr}]] {
      set slab [expr {100000 * (2 + $side) + $s * 1000 + $j}]
      node $slab $x $y $zSlab
      rigidLink beam $g $slab
      set rail [expr {10000 * $side + $i}]
      set joint [expr {($j == 0 && $s > 0) || ($j == $nPer && $s < $nSpan - 1)}]
      set mxy [expr {$joint ? 3 : 1}]
      set mz [expr {$joint ? 4 : 2}]
      set mr [expr {$joint ? 9 : 8}]
      # local x = +Z (slab to rail), local y = Y, local z = -X: dirs z, y, x, roll
      element twoNodeLink $eleTag $slab $rail -mat $mz $mxy $mxy $mr -dir 1 2 3 6
      incr eleTag
    }
    if {$j > 0} {
      element elasticBeamColumn $eleTag [expr {$g - 1}] $g 8.343 $Eg $Gg 16.815 9.0 69.282 1 -mass 20857.5
      incr eleTag
    }
  }
  lappend midNodes [expr {100000 + $s * 1000 + $nPer / 2}]
}

# --- piers: 600000 + p*10 + level (level 0 at the base) ---
set nPierEle 4
for {set p 1} {$p < $nSpan} {incr p} {
  set x [expr {$p * $Ls}]
  for {set k 0} {$k <= $nPierEle} {incr k} {
    node [expr {600000 + $p * 10 + $k}] $x 0 [expr {$zPierTop - $hPier + $k * $hPier / $nPierEle}]
  }
  fix [expr {600000 + $p * 10}] 1 1 1 1 1 1
  for {set k 0} {$k < $nPierEle} {incr k} {
    element elasticBeamColumn $eleTag [expr {600000 + $p * 10 + $k}] [expr {600000 + $p * 10 + $k + 1}] \
        15.86 $Ep $Gp 97.85 29.24 68.61 2 -mass 39650
    incr eleTag
  }
}

# --- bearings: two per girder end; 500000 + span*100 + end*10 + side*2 + (0 top, 1 bottom) ---
for {set s 0} {$s < $nSpan} {incr s} {
  foreach end {0 1} {
    set j [expr {$end == 0 ? 0 : $nPer}]
    set g [expr {100000 + $s * 1000 + $j}]
    set x [expr {($s * $nPer + $j) * $le}]
    set p [expr {$s + $end}]   ;# pier index under this end (0 and 7 are abutments)
    foreach side {0 1} y [list $yBear [expr {-$yBear}]] {
      set top [expr {500000 + $s * 100 + $end * 10 + $side * 2}]
      set bot [expr {$top + 1}]
      node $top $x $y $zBearTop
      node $bot $x $y $zBearBot
      rigidLink beam $g $top
      if {$p == 0 || $p == $nSpan} {
        fix $bot 1 1 1 1 1 1
      } else {
        rigidLink beam [expr {600000 + $p * 10 + $nPierEle}] $bot
      }
      # local x = -Z (top to bottom), local y = Y, local z = x cross y = +X
      set mx [expr {$end == 0 ? 5 : 6}]
      element twoNodeLink $eleTag $top $bot -mat 7 5 $mx -dir 1 2 3
      incr eleTag
    }
  }
}

puts "seven_span: [llength [getNodeTags]] nodes, [llength [getEleTags]] elements, rail element [format %.4f $le] m"

# --- modal analysis ---
constraints Transformation
numberer RCM
system UmfPack
set lam [eigen 10]
set freqs {}
foreach l $lam { lappend freqs [format %.4f [expr {sqrt($l) / (2 * acos(-1))}]] }
puts "seven_span: first 10 frequencies (Hz): $freqs"
set fh [open $outDir/frequencies.txt w]
puts $fh [join $freqs \n]
close $fh

# --- moving constant loads: 4 axles, 40 kN per wheel, 20 m/s ---
set V 20.0
set P 40000.0
set axles {0.0 2.5 17.5 20.0}
set tau [expr {$le / $V}]
set tTotal [expr {($nRail * $le + [lindex $axles end]) / $V}]
if {$nSteps < 0} { set nSteps [expr {int(ceil($tTotal / 0.001))}] }
set pat 1
for {set i 0} {$i <= $nRail} {incr i} {
  set x [expr {$i * $le}]
  set times {}; set values {}
  foreach d $axles {
    set t [expr {($x + $d) / $V}]
    lappend times [expr {$t - $tau}] $t [expr {$t + $tau}]
    lappend values 0.0 1.0 0.0
  }
  foreach base {10000 20000} {
    pattern Plain $pat [list Path -time $times -values $values] {
      load [expr {$base + $i}] 0 0 [expr {-$P}] 0 0 0
    }
    incr pat
  }
}

recorder Node -file $outDir/midspan_uz.out -time -node {*}$midNodes -dof 3 disp

wipeAnalysis
constraints Transformation
numberer RCM
system UmfPack
test NormUnbalance 1.0e-2 10
algorithm $algo
integrator Newmark 0.5 0.25
analysis Transient
set t0 [clock milliseconds]
set rc [analyze $nSteps 0.001]
set wall [expr {([clock milliseconds] - $t0) / 1000.0}]
set minU 0.0
foreach n $midNodes { }
puts "seven_span: analyze $nSteps steps ($algo) returned $rc in $wall s ([format %.3f [expr {1000.0 * $wall / max(1, $nSteps)}]] ms/step)"
puts "seven_span: mid-span deflections of spans 1-7 at t = [getTime %.3f] s: [lmap n $midNodes {format %.3e [nodeDisp $n 3]}]"
