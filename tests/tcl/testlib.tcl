# Small assertion helpers for the Tcl regression tests (a failure raises a Tcl error,
# so wrisees exits non-zero and CTest reports the test as failed).
set ::outDir [expr {$argc > 0 ? [lindex $argv 0] : "tcl_out"}]
file mkdir $::outDir
set ::nChecks 0

proc assertClose {what got want {rtol 1e-9} {atol 0.0}} {
  incr ::nChecks
  set err [expr {abs($got - $want)}]
  if {$err > $atol + $rtol * abs($want)} {
    error "FAIL $what: got $got, expected $want (|diff| $err > [expr {$atol + $rtol * abs($want)}])"
  }
}
proc assertTrue {what cond} {
  incr ::nChecks
  if {![uplevel 1 [list expr $cond]]} { error "FAIL $what: condition {$cond} is false" }
}
# The script must fail with a message matching the glob pattern.
proc expectError {what script pattern} {
  incr ::nChecks
  if {[catch {uplevel 1 $script} msg] == 0} { error "FAIL $what: no error raised (result '$msg')" }
  if {![string match $pattern $msg]} { error "FAIL $what: message '$msg' does not match '$pattern'" }
}
proc done {} { puts stdout "ok: $::nChecks checks" }

# A file's bytes (for byte-for-byte comparisons of records).
proc fileBytes {path} { set h [open $path rb]; set b [read $h]; close $h; return $b }
# The non-blank lines of a recorder file, each a list of numbers.
proc readRows {file} {
  set f [open $file]; set data [read $f]; close $f
  # an unterminated last line is a fragment cut by SIGKILL (docs/commands.md, Durability)
  if {[string index $data end] ne "\n"} { set data [string range $data 0 [string last "\n" $data]] }
  set rows {}
  foreach line [split $data \n] { if {[string trim $line] ne ""} { lappend rows $line } }
  return $rows
}
# Largest |a - b| over the rows of column c of two recorder histories, and the scale: the
# largest |value| of the history named by scaleFrom (a or b). Returns {worst scale}.
proc columnDiff {a b c {scaleFrom a}} {
  set scale 0.0; set worst 0.0
  foreach ra $a rb $b {
    set x [lindex $ra $c]; set y [lindex $rb $c]
    set scale [expr {max($scale, abs($scaleFrom eq "a" ? $x : $y))}]
    set worst [expr {max($worst, abs($x - $y))}]
  }
  return [list $worst $scale]
}

# The models of the low-rank and condensed-iteration tests (docs/fe-core.md §5b, §5d):
# 40 linear beam elements on 41 nodes (123 equations) and one P-Delta column under mid-span
# (the state-dependent element; withColumn 0: none); withColumn 2 adds a strongly nonlinear damper (F = C |v|^1.5) at node 31.
proc beamWithColumn {{withColumn 1}} {
  wipe
  model BasicBuilder -ndm 2 -ndf 3
  for {set i 0} {$i <= 40} {incr i} { node [expr {$i + 1}] [expr {$i * 0.5}] 0.0 -mass 50 50 0 }
  fix 1 1 1 0; fix 41 0 1 0
  node 100 10.0 -4.0; fix 100 1 1 1
  geomTransf Linear 1; geomTransf PDelta 2
  for {set i 1} {$i <= 40} {incr i} {
    element elasticBeamColumn $i $i [expr {$i + 1}] 0.02 2e11 4e-4 1
  }
  if {$withColumn} { element elasticBeamColumn 200 100 21 0.004 2e11 2e-6 2 }
  if {$withColumn == 2} {
    node 101 15.0 0.0; fix 101 1 1 1
    uniaxialMaterial Viscous 7 1e5 1.5
    element zeroLength 300 101 31 -mat 7 -dir 2
  }
  rayleigh 0.1 0 0.0002 0
}
# Two flat histories (lists of numbers) equal to 1e-9 of the reference's largest value.
proc compareHistories {what h ref reference} {
  set scale 0.0
  foreach v $ref { set scale [expr {max($scale, abs($v))}] }
  assertTrue "$what moves" {$scale > 1e-5}
  set worst 0.0
  foreach a $h b $ref { set worst [expr {max($worst, abs($a - $b))}] }
  assertTrue "$what: same history as $reference (max diff $worst of $scale)" {$worst <= 1e-9 * $scale}
}

# Independent Hertz for a cylinder r0 on a circular crown R (exact elliptic integrals by the
# arithmetic-geometric mean, written here apart from the kernel): A = 1/(2 r0), B = 1/(2 R),
# q = A/B, e^2 from q = (1-m)(K-E)/(E-(1-m)K). Returns a dict with A, B, Es = E/(2(1-nu^2)),
# the coefficients mM, nm, r and CH (N = CH delta^1.5).
proc agm {m} {
  set a 1.0; set b [expr {sqrt(1-$m)}]; set s [expr {0.5*$m}]; set p 0.5
  for {set i 0} {$i < 30} {incr i} {
    set an [expr {0.5*($a+$b)}]; set bn [expr {sqrt($a*$b)}]; set c [expr {0.5*($a-$b)}]
    set p [expr {2*$p}]; set s [expr {$s + $p*$c*$c}]; set a $an; set b $bn
  }
  set K [expr {acos(-1)/(2*$a)}]
  return [list $K [expr {$K*(1-$s)}]]
}
proc hertzCylinderOnCrown {r0 R E nu} {
  set A [expr {1/(2*$r0)}]; set B [expr {1/(2*$R)}]; set q [expr {$A/$B}]
  set lo 0.0; set hi 0.999999999
  for {set i 0} {$i < 100} {incr i} {
    set m [expr {0.5*($lo+$hi)}]
    lassign [agm $m] K Ei
    set qm [expr {(1-$m)*($K-$Ei)/($Ei-(1-$m)*$K)}]
    if {$qm > $q} { set lo $m } else { set hi $m }
  }
  lassign [agm $m] K Ei
  set mM [expr {pow(2*$Ei/(acos(-1)*(1-$m)), 1.0/3)}]
  set nm [expr {$mM*sqrt(1-$m)}]
  set rr [expr {$K*$nm*$nm/$Ei}]
  set Es [expr {$E/(2*(1-$nu*$nu))}]
  set CH [expr {(4.0*$Es/3.0)/(pow($rr, 1.5)*sqrt($A+$B))}]
  return [dict create A $A B $B Es $Es mM $mM nm $nm rr $rr CH $CH]
}
