# Rail irregularity on the WRI element (docs/wri-element.md, "Irregularity"): a cylinder rolling
# slowly on a rigid crown over a vertical sine follows it — z_w(t) - z_w(0) equals
# z_irr(x(t)) - z_irr(x0), the closed form of the kinematics, to the dynamic correction
# (m w^2 A against the contact stiffness: < 0.05 um here); then the errors: a wheel that
# runs past the file's range, bad files, and an irregularity given in millimetres; the
# generator (`trackIrregularity` and build/track_irregularity: one code path, the same files
# for the same seed) and its option errors.
source testlib.tcl
set A 1.0e-3; set lambda 4.0; set V 2.0; set x0 1.0; set m 1000.0; set g 9.81
set pi [expr {acos(-1)}]
proc zIrr {x} { global A lambda pi; expr {$A * sin(2 * $pi * $x / $lambda)} }
set f [open $::outDir/irr_sine.txt w]
puts $f "# x z y \[m\]: a vertical sine A = $A m, wavelength $lambda m"
for {set i 0} {$i <= 260} {incr i} {
  set x [expr {-1.0 + 0.05 * $i}]
  puts $f "$x [zIrr $x] 0.0"
}
close $f

proc build {irrFile {steps 0}} {
  global x0 m g
  wipe
  model BasicBuilder -ndm 3 -ndf 6
  node 1 0.0 0.75 0.0; node 2 20.0 0.75 0.0
  node 10 $x0 0.75 0.45 -mass $m $m $m 0 0 0
  fix 1 1 1 1 1 1 1; fix 2 1 1 1 1 1 1; fix 10 1 1 0 1 1 1
  element WRI 1 10 -rail 1 2 -v 2.0 -side left -wheel conical 0.0 -cant 0 -r0 0.45 \
      -railProfile circle 0.3 -creep none -irregularity $irrFile
  timeSeries Constant 1
  pattern Plain 1 1 { load 10 0 0 [expr {-$m * $g}] 0 0 0 }
  constraints Transformation; numberer RCM; system UmfPack
  test NormUnbalance 1e-6 30 0; algorithm Newton; integrator LoadControl 1.0
  analysis Static
  if {[analyze 1] != 0} { error "static stage failed" }
  loadConst -time 0.0
  wipeAnalysis
  constraints Transformation; numberer RCM; system UmfPack
  test NormUnbalance 1e-6 30 0; algorithm Newton; integrator Newmark 0.5 0.25
  analysis Transient
}
build $::outDir/irr_sine.txt
set z0 [nodeDisp 10 3]
set worst 0.0; set peak 0.0
for {set i 1} {$i <= 400} {incr i} {
  if {[analyze 1 0.01] != 0} { error "step $i failed" }
  set x [expr {$x0 + $V * [getTime]}]
  set want [expr {[zIrr $x] - [zIrr $x0]}]
  set worst [expr {max($worst, abs([nodeDisp 10 3] - $z0 - $want))}]
  set peak [expr {max($peak, abs($want))}]
}
puts "wheel over a ${A} m vertical sine: largest deviation from the irregularity's own path [format %.3e $worst] m (path range [format %.3e $peak] m)"
assertTrue "the path spans the sine" {$peak > 1.9 * $A}
assertTrue "the wheel follows the irregularity to 0.05 um" {$worst < 5e-8}
# the element's datum (seat) absorbs the irregularity at the reference station
assertClose "seat shift includes z_irr(x0)" [lindex [eleResponse 1 datum] 0] [expr {-[zIrr $x0]}] 1e-9 1e-12

# running past the file: the station leaves x = 12 m at t = 5.5 s
set f [open $::outDir/irr_short.txt w]
foreach x {-1 0 2 4 6} { puts $f "$x 0 0" }
close $f
build $::outDir/irr_short.txt
expectError "station past the irregularity file" {
  for {set i 0} {$i < 400} {incr i} { analyze 1 0.01 }
} "*element WRI 1: the wheel's station x = 6.0* is outside its -irregularity file (x from -1.0* to 6.0* m)*"
assertTrue "steps before the end were committed" {[getTime] > 2.49 && [getTime] < 2.51}

# bad files are errors of the element command naming the option
proc wri {file} {
  wipe
  model BasicBuilder -ndm 3 -ndf 6
  node 1 0.0 0.75 0.0; node 2 20.0 0.75 0.0; node 10 1.0 0.75 0.45
  element WRI 1 10 -rail 1 2 -v 2.0 -side left -wheel conical 0.0 -cant 0 -r0 0.45 -railProfile circle 0.3 -irregularity $file
}
foreach {name text pattern} {
  unsorted "0 0 0\n2 0 0\n1 0 0\n3 0 0\n" "*-irregularity: irregularity file '*': x must increase strictly: line 3 (x = 1.0*"
  nan "0 0 0\n1 nan 0\n2 0 0\n3 0 0\n" "*-irregularity: irregularity file '*': line 2 is not a finite number*"
  step "0 0 0\n1 0 0\n1.001 0.04 0\n2 0.04 0\n3 0.04 0\n" "*-irregularity: irregularity file '*': line 3: z changes by 40 mm over 1 mm (x = 1 to 1.001 m), a slope of 40, more than 0.05*a spline through it would swing*"
  kink "0 0 0\n0.58 0 0\n0.6 0 0.0008\n0.62 0 0\n1.2 0 0\n" "*-irregularity: irregularity file '*': line 3: y bends with a curvature of -4 1/m (a radius of 0.25 m) at x = 0.6 m, more than 2 1/m*"
  huge "0 0 0\n1 1e999 0\n2 0 0\n3 0 0\n" "*-irregularity: irregularity file '*' line 2: '1e999' is beyond the range of a double*"
  few "0 0 0\n1 0 0\n2 0 0\n" "*-irregularity: *needs at least 4 points (or 2: a straight line), got 3*"
  mm "0 0 0\n1 1.5 0\n2 0 0\n3 0 0\n" "*-irregularity: *a deviation of 1.5* m is more than 0.05* m: the file must be in metres*"
  columns "0 0\n1 0\n" "*-irregularity: *line 1: expected 3 columns (x z y) or 4 (x z y 0), got 2*"
} {
  set f [open $::outDir/irr_$name.txt w]; puts -nonewline $f [subst -nocommands -novariables $text]; close $f
  expectError "irregularity file: $name" {wri $::outDir/irr_$name.txt} $pattern
}
# A subnormal is a number; a constant 6 mm offset is legal data (the datum follows the rail's
# surface at the start station, docs/wri-element.md "Vertical datum"), not a placement error.
set f [open $::outDir/irr_sub.txt w]; puts $f "0 0 0\n1 1e-310 0\n2 0 0\n3 0 0"; close $f
wri $::outDir/irr_sub.txt
assertClose "subnormal accepted: no shift" [lindex [eleResponse 1 datum] 0] 0.0 0 1e-15
set f [open $::outDir/irr_6mm.txt w]; puts $f "0 0.006 0\n10 0.006 0\n20 0.006 0\n30 0.006 0"; close $f
wri $::outDir/irr_6mm.txt
assertClose "constant 6 mm offset: the seat follows the surface" [lindex [eleResponse 1 datum] 0] -0.006 1e-9
assertClose "constant 6 mm offset: the placement is nominal" [lindex [eleResponse 1 datum] 1] 0.0 0 0
# --- generator ---
set gen [trackIrregularity -psd germanLow -length 60 -dx 0.25 -lambda 2 50 -seed 3 -out $::outDir/gen_tcl]
assertTrue "generator result" {[dict get $gen points] == 241 && [llength [dict get $gen files]] == 2}
assertTrue "RMS vertical of a German low-disturbance sample is a few mm" {[dict get $gen rmsVertical] > 2e-4 && [dict get $gen rmsVertical] < 1e-2}
set tool [file join [file dirname [info nameofexecutable]] track_irregularity]
exec $tool -psd germanLow -length 60 -dx 0.25 -lambda 2 50 -seed 3 -out $::outDir/gen_tool
proc slurp {f} { set h [open $f]; set t [read $h]; close $h; return $t }
foreach side {left right} {
  assertTrue "tool and command write the same $side file" {[slurp $::outDir/gen_tcl.$side] eq [slurp $::outDir/gen_tool.$side]}
}
trackIrregularity -psd germanLow -length 60 -dx 0.25 -lambda 2 50 -seed 4 -out $::outDir/gen_seed4
assertTrue "another seed, another sample" {[slurp $::outDir/gen_tcl.left] ne [slurp $::outDir/gen_seed4.left]}
# a generated file drives the element: the cylinder follows the left rail's vertical deviation
build $::outDir/gen_tcl.left
proc zFile {x} {
  set best {}
  foreach line [split [slurp $::outDir/gen_tcl.left] \n] {
    if {[string index $line 0] eq "#" || [string trim $line] eq ""} { continue }
    lassign $line xi zi
    if {abs($xi - $x) < 1e-9} { return $zi }
  }
  error "no row at x = $x"
}
set z0 [nodeDisp 10 3]
for {set i 1} {$i <= 100} {incr i} { if {[analyze 1 0.01] != 0} { error "generated irregularity: step $i failed" } }
# x = 1 + 2 * 1.0 = 3.0 m is a row of the file (dx 0.25). The wheel starts at rest on a
# sloped profile, so the undamped contact mode (160 Hz, not resolved by dt = 0.01 s) carries a
# transient of slope x V / omega_n ~ 2 um: the check is to 5 um of a ~1 mm motion.
set moved [expr {[zFile 3.0] - [zFile 1.0]}]
assertTrue "the generated profile moves the wheel by more than 0.1 mm here" {abs($moved) > 1e-4}
assertClose "the wheel follows the generated profile" [expr {[nodeDisp 10 3] - $z0}] $moved 0 5e-6
expectError "generator: unknown spectrum" {trackIrregularity -psd germanMedium -length 10 -out $::outDir/x} \
    "trackIrregularity: -psd: expected germanLow, germanHigh, fra1 ... fra6 or file path, got 'germanMedium'*"
expectError "generator: no length" {trackIrregularity -psd fra5 -out $::outDir/x} "*missing -length L (m)*"
expectError "generator: band below the step" {trackIrregularity -psd fra5 -length 10 -dx 1 -lambda 1 20 -out $::outDir/x} \
    "*-lambda min 1.0* m is shorter than 4 -dx*"
expectError "generator: unwritable output" {trackIrregularity -psd fra5 -length 10 -out /no/such/dir/x} "*-out: cannot write '/no/such/dir/x.left'*"
# The generator refuses what the element cannot read (and leaves no files behind).
expectError "generator: -x0 1e17 (no distinct x)" {trackIrregularity -psd germanLow -length 60 -x0 1e17 -out $::outDir/g_x0} \
    "*the generated track is not one the WRI element can use (files removed)*x must increase strictly*"
assertTrue "generator: no file left after a refusal" {![file exists $::outDir/g_x0.left] && ![file exists $::outDir/g_x0.right]}
expectError "generator: -length 0.5 (3 rows)" {trackIrregularity -psd germanLow -length 0.5 -dx 0.25 -lambda 1 2 -out $::outDir/g_short} \
    "*not one the WRI element can use*needs at least 4 points*"
expectError "generator: fra1 up to 5000 m (0.4 m deviations)" {trackIrregularity -psd fra1 -lambda 1 5000 -length 228 -out $::outDir/g_long} \
    "*not one the WRI element can use*a deviation of 0.3* m is more than 0.05*"
expectError "generator: cost beyond a minute" {trackIrregularity -psd germanLow -length 1e5 -terms 1e6 -out $::outDir/g_cost} \
    "*4e+05 points x 1000000 terms = 4e+11 sums per component, more than 1e+10*fewer -terms*"
# a PSD table whose wavelengths lie outside the band: not an all-zero track
set f [open $::outDir/psd_off.txt w]; puts $f "100 1e-6 1e-6 1e-6 1e-6\n200 1e-6 1e-6 1e-6 1e-6"; close $f
expectError "generator: PSD table outside the band" {trackIrregularity -psd file $::outDir/psd_off.txt -length 30 -lambda 1 20 -out $::outDir/g_off} \
    "*the spectrum is zero at every wavelength from 1.0* to 20.0* m*"
# seeds are 64-bit integers, parsed exactly: 2^53 and 2^53 + 1 give two tracks
trackIrregularity -psd germanLow -length 20 -seed 9007199254740992 -out $::outDir/g_s0
trackIrregularity -psd germanLow -length 20 -seed 9007199254740993 -out $::outDir/g_s1
assertTrue "generator: seed 2^53 + 1 is its own seed" {[slurp $::outDir/g_s0.left] ne [slurp $::outDir/g_s1.left]}
trackIrregularity -psd germanLow -length 20 -seed 18446744073709551615 -out $::outDir/g_smax
expectError "generator: seed 2^64" {trackIrregularity -psd germanLow -length 20 -seed 18446744073709551616 -out $::outDir/g_s2} \
    "*-seed: expected an integer from 0 to 18446744073709551615, got '18446744073709551616'*"
expectError "missing irregularity file" {wri $::outDir/no_such_irregularity.txt} "*-irregularity: cannot open irregularity file*no_such_irregularity.txt*"
done
