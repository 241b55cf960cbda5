# Seven-span simply supported bridge of Gu et al. (2022), Section 3.1, Tables 1-2.
#
#   wrisees examples/bridge/seven_span.tcl ?nSteps? ?railElementLength? ?outDir? ?algorithm? ?systemOptions?
#
# nSteps   transient steps (default: the whole crossing of the 4-axle load, ~12.4 s)
# railElementLength   rail element length in m (default 0.6, the fastener spacing)
# outDir   where recorder files go (default results/seven_span)
# algorithm   Newton (default) or Linear
# systemOptions   extra `system UmfPack` options of the transient analysis (e.g. -fullIterations,
#                 -fullFactor: for timing comparisons; docs/commands.md)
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
set sysOpts     [expr {$argc > 4 ? [lindex $argv 4] : ""}]
file mkdir $outDir

source [file join [file dirname [info script]] seven_span_model.tcl]
buildSevenSpan $le0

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
sevenSpanPathLoads $axles $V $P

recorder Node -file $outDir/midspan_uz.out -time -node {*}$midNodes -dof 3 disp

wipeAnalysis
constraints Transformation
numberer RCM
system UmfPack {*}$sysOpts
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
