# -staticCreep rolling (docs/wri-element.md, "Static stages"): steady-rolling creep forces in a
# static analysis. The Manchester benchmark A-2.2 as an FE model through the element
# (examples/benchmarks/manchester_a22/manchester_a22.tcl: prescribed poses and pitch rates,
# a 10 kN load, one static analysis per wheel) gives the forces, creepages and wheel heights of
# build/manchester_a22, which drives the contact kernel directly, for both creep laws.
source testlib.tcl
set bench [file normalize ../../examples/benchmarks/manchester_a22]
set tool [file join [file dirname [info nameofexecutable]] manchester_a22]
exec $tool $bench/reference_a22.csv $::outDir/manchester_tool.md --csv $::outDir/manchester_tool.csv
proc readCsv {file} {
  set f [open $file]; set lines [lrange [split [string trim [read $f]] \n] 1 end]; close $f
  set out {}
  foreach l $lines { set r [split $l ,]; dict set out [join [lrange $r 0 2] ,] [lrange $r 3 end] }
  return $out
}
set want [readCsv $::outDir/manchester_tool.csv]
foreach law {polach she} {
  exec [info nameofexecutable] $bench/manchester_a22.tcl $bench/reference_a22.csv $::outDir/manchester_$law.csv $law 2>@1
  set got [readCsv $::outDir/manchester_$law.csv]
  set worstF 0.0; set n 0
  dict for {key vals} $got {
    lassign $vals ok zW fn fx fs cksi ceta cphi
    lassign [dict get $want $key] okT zWT fnT fxT fsT cksiT cetaT cphiT
    assertTrue "$key: equilibrium in both" {$ok == 1 && $okT == 1}
    assertClose "$key: wheel height" $zW $zWT 0 1e-6
    foreach q {fn fx fs} { assertClose "$key: $q" [set $q] [set ${q}T] 0 1e-3 }
    foreach q {cksi ceta cphi} { assertClose "$key: $q" [set $q] [set ${q}T] 1e-6 1e-12 }
    set worstF [expr {max($worstF, abs($fn - $fnT), abs($fx - $fxT), abs($fs - $fsT))}]
    incr n
  }
  assertClose "$law: every wheel of every case" $n 42 0 0
  puts "Manchester A-2.2 through the element ($law): $n wheels, forces within [format %.2e $worstF] N of the kernel tool"
}

# Without the option a static analysis has no creep forces: the same wheel carries only N.
proc pressedWheel {extra} {
  wipe
  model BasicBuilder -ndm 3 -ndf 6
  node 1 -0.3 0.75 0.0; node 2 0.3 0.75 0.0; fix 1 1 1 1 1 1 1; fix 2 1 1 1 1 1 1
  node 10 0.0 0.75 [expr {0.46 - 1e-4}] -vel 0 0 0 0 0.02 0
  element WRI 1 10 -rail 1 2 -v 2.0 -side left -r0 0.46 -datum nodes {*}$extra
  fix 10 1 1 0 1 1 1
  timeSeries Constant 1
  pattern Plain 1 1 { load 10 0 0 -1.0e4 0 0 0 }
  constraints Plain; numberer Plain; system UmfPack; test NormUnbalance 1e-6 50; algorithm Newton
  integrator LoadControl 1.0; analysis Static
  if {[analyze 1] != 0} { error "pressed wheel failed" }
  return [eleResponse 1 contactForce]
}
lassign [pressedWheel {}] N Fx Fy
assertClose "static, no -staticCreep: no longitudinal creep force" $Fx 0.0 0 0
assertClose "static, no -staticCreep: no lateral creep force" $Fy 0.0 0 0
lassign [pressedWheel {-staticCreep rolling}] N Fx Fy
# The pitch rate 0.02 rad/s above V/r0 drives the wheel faster than it rolls: a braking creep.
assertTrue "static, -staticCreep rolling: a longitudinal creep force" {abs($Fx) > 1.0}

expectError "-staticCreep rolling without speed" {
  wipe; model BasicBuilder -ndm 3 -ndf 6; node 1 0 0.75 0; node 2 1 0.75 0; node 3 0.5 0.75 0.43
  element WRI 1 3 -rail 1 2 -v 0 -side left -staticCreep rolling
} "*-staticCreep rolling needs -v > 0*"
expectError "-staticCreep rolling with -creep none" {
  wipe; model BasicBuilder -ndm 3 -ndf 6; node 1 0 0.75 0; node 2 1 0.75 0; node 3 0.5 0.75 0.43
  element WRI 1 3 -rail 1 2 -v 20 -side left -creep none -staticCreep rolling
} "*-staticCreep rolling with -creep none*"
expectError "-staticCreep bad" {
  wipe; model BasicBuilder -ndm 3 -ndf 6; node 1 0 0.75 0; node 2 1 0.75 0; node 3 0.5 0.75 0.43
  element WRI 1 3 -rail 1 2 -v 20 -side left -staticCreep yes
} "*-staticCreep: expected none*or rolling*got 'yes'*"
done
