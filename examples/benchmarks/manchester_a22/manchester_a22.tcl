# The Manchester contact benchmark A-2.2 as an FE model through the WRI element: each wheel of
# each case is a static analysis with -staticCreep rolling (steady rolling at 2 m/s), the
# wheel node's lateral position, roll, yaw and longitudinal position prescribed by sp, its pitch
# rate given as the node's velocity, and a 10 kN vertical load that the analysis balances.
# The same setup as build/manchester_a22 (docs/contact-theory.md §8), which drives the kernel
# directly; writes the same quantities in CONTACT's frame and units.
#
#   wrisees manchester_a22.tcl reference_a22.csv out.csv ?polach|she? ?cases?
#
# cases: "all" (default) or a list of case numbers. Prints one line per wheel and case.
if {$argc < 2} { error "usage: wrisees manchester_a22.tcl reference_a22.csv out.csv ?polach|she? ?cases?" }
lassign $argv refFile outFile law cases
if {$law eq ""} { set law polach }
if {$law ni {polach she}} { error "manchester_a22.tcl: creep law: expected polach or she, got '$law'" }
if {$cases eq ""} { set cases all }

set r0 0.46; set V 2.0; set e0 0.75; set load 1.0e4
set nu 0.28; set E [expr {2.0 * 82e9 * (1.0 + $nu)}]

# One wheel: CONTACT's left wheel is wrisees' left (+y) side, its right wheel the -y side;
# CONTACT's frame is ours turned half a turn about x (y and z, and roll and yaw alike, flip).
proc solveWheel {wheel yMm roll yaw vpitch} {
  global r0 V e0 load nu E law
  set side [expr {$wheel eq "left" ? 1 : -1}]
  set e [expr {$side * $e0}]
  set y [expr {-$yMm * 1e-3}]; set phi $roll; set psi [expr {-$yaw}]
  wipe
  model BasicBuilder -ndm 3 -ndf 6
  node 1 -0.3 $e 0.0; node 2 0.3 $e 0.0
  fix 1 1 1 1 1 1 1; fix 2 1 1 1 1 1 1
  # The wheel centre of a rigid wheelset: centre + Rz(psi) Rx(phi) (0, e, 0); the node starts
  # 12 mm low, so Newton comes down the Hertz law from an overlap (from a gap it has no tangent).
  set omega [expr {-$vpitch - $V / $r0}]
  node 10 0.0 $e [expr {$r0 - 0.012}] -vel 0 0 0 0 $omega 0
  element WRI 1 10 -rail 1 2 -v $V -side [expr {$side > 0 ? "left" : "right"}] -r0 $r0 -E $E -nu $nu -mu 0.3 \
      -creep $law -datum nodes -staticCreep rolling
  timeSeries Constant 1
  pattern Plain 1 1 {
    load 10 0 0 [expr {-$load}] 0 0 0
    sp 10 1 [expr {-sin($psi) * cos($phi) * $e}]
    sp 10 2 [expr {$y + $e * (cos($psi) * cos($phi) - 1.0)}]
    sp 10 4 $phi
    sp 10 5 0.0
    sp 10 6 $psi
  }
  constraints Transformation; numberer Plain; system UmfPack
  test NormUnbalance 1e-6 100; algorithm Newton; integrator LoadControl 1.0
  analysis Static
  if {[analyze 1] != 0} { return {} }
  lassign [eleResponse 1 contactForce] N Fx Fy
  lassign [eleResponse 1 creepage] xix xiy spin
  set zWheel [expr {-([nodeCoord 10 3] + [nodeDisp 10 3]) * 1e3}]
  # CONTACT's signs (manchester_a22.cpp, solve): FX and CKSI flip, spin per mm.
  return [list $zWheel $N [expr {-$Fx}] $Fy [expr {-$xix}] $xiy [expr {$spin * 1e-3}]]
}

set f [open $refFile]
set rows {}
foreach line [split [read $f] \n] {
  if {$line eq "" || [string index $line 0] eq "#"} continue
  lappend rows [split $line ,]
}
close $f
set out [open $outFile w]
puts $out "law,wheel,case,ok,zWheel,fn,fx,fs,cksi,ceta,cphi"
set t0 [clock milliseconds]
set n 0
foreach r $rows {
  lassign $r wheel kase y z roll yaw vx vpitch
  if {$cases ne "all" && $kase ni $cases} continue
  set res [solveWheel $wheel $y $roll $yaw $vpitch]
  incr n
  if {$res eq {}} {
    puts $out "$law,$wheel,$kase,0,,,,,,,"
    puts stderr "$wheel $kase: no equilibrium"
    continue
  }
  puts $out "$law,$wheel,$kase,1,[join $res ,]"
  lassign $res zW N Fx Fy
  puts stderr [format "%-5s %2d: y %5.1f mm  FN %8.1f  FX %8.1f  FS %8.1f N" $wheel $kase $y $N $Fx $Fy]
}
close $out
puts stderr "manchester_a22.tcl: $n wheels ($law) in [expr {[clock milliseconds] - $t0}] ms; wrote $outFile"
