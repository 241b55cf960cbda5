# Profile point files (docs/wri-element.md, "Profile files"): the vertical datum of a file is
# explicit (-railFileDatum node|top), so both layouts of a four-column rail file reproduce the
# built-in circular crown; a wrong datum is caught as a placement error, not run.
source testlib.tcl
set R 0.3; set railTop 0.15
proc writeCrown {path fromNode} {
  global R railTop
  set f [open $path w]
  puts $f "# index y z flag: a circular crown R = $R m sampled every 0.5 mm"
  set i 0
  for {set k -60} {$k <= 60} {incr k} {
    set y [expr {0.5e-3 * $k}]
    set z [expr {-($R - sqrt($R*$R - $y*$y)) + ($fromNode ? $railTop : 0.0)}]
    puts $f "[incr i] $y $z 0"
  }
  close $f
}
writeCrown $::outDir/crown_top.txt 0
writeCrown $::outDir/crown_node.txt 1
proc approach {railOptions} {
  wipe
  model BasicBuilder -ndm 3 -ndf 6
  node 1 0.0 0.75 0.0; node 2 1.0 0.75 0.0
  node 10 0.4 0.75 [expr {$::railTop + 0.45}]
  fix 1 1 1 1 1 1 1; fix 2 1 1 1 1 1 1; fix 10 1 1 0 1 1 1
  element WRI 1 10 -rail 1 2 -v 0 -side left -wheel conical 0.0 -cant 0 -r0 0.45 -railTop $::railTop \
      -creep none {*}$railOptions
  timeSeries Linear 1
  pattern Plain 1 1 { load 10 0 0 -1.0e5 0 0 0 }
  constraints Transformation; numberer RCM; system UmfPack
  test NormUnbalance 1e-4 30 0; algorithm Newton; integrator LoadControl 1.0
  analysis Static
  if {[analyze 1] != 0} { error "analyze failed for $railOptions" }
  return [list [expr {-[nodeDisp 10 3]}] [lindex [eleResponse 1 datum] 0]]
}
lassign [approach [list -railProfile circle $R]] dBuiltIn sBuiltIn
lassign [approach [list -railProfile file $::outDir/crown_top.txt -railFileDatum top]] dTop sTop
lassign [approach [list -railProfile file $::outDir/crown_node.txt]] dNode sNode
lassign [approach [list -railProfile file $::outDir/crown_node.txt -railFileDatum node]] dNode2 sNode2
puts "approach: built-in [format %.6e $dBuiltIn], file z from the top [format %.6e $dTop], from the node [format %.6e $dNode] m; seat shifts $sBuiltIn $sTop $sNode"
# The spline through 0.5 mm samples of the crown is within ~1e-10 m of it near the top.
assertClose "file measured from the top" $dTop $dBuiltIn 1e-5
assertClose "file measured from the node (4-column default)" $dNode $dBuiltIn 1e-5
assertClose "-railFileDatum node = the 4-column default" $dNode2 $dNode 1e-12
assertClose "seat shift, top layout" $sTop $sBuiltIn 0 1e-9
assertClose "seat shift, node layout" $sNode $sBuiltIn 0 1e-9
# The published layout (z from the top) read as if from the node puts the head 0.15 m low:
expectError "wrong datum" {approach [list -railProfile file $::outDir/crown_top.txt -railFileDatum node]} \
    "*at the nominal pose*the wheel profile is 150.00 mm above the rail profile*-railFileDatum*"
expectError "bad -fileDatum" {approach [list -railProfile file $::outDir/crown_top.txt -railFileDatum rail]} \
    "*-railFileDatum: expected node or top, got 'rail'*"

# A wheel file whose y axis points towards the track centre (flange at y > 0, as the published
# example's left-wheel file) is refused with the way out; mirrored with -fileFlipY it runs.
proc writeWheel {path flangeSign} {
  set f [open $path w]
  set i 0
  for {set k -65} {$k <= 65} {incr k} {
    set y [expr {1e-3 * $k}]
    set yf [expr {$flangeSign * $y}]
    # 1:20 tread, a 28 mm flange 50 mm from the datum on the flange side
    set F [expr {-0.05 * $yf + 0.028 * exp(-((($yf + 0.05) / 0.008) ** 2))}]
    puts $f "[incr i] $y [expr {-(0.45 + $F)}] 0"
  }
  close $f
}
writeWheel $::outDir/wheel_ok.txt 1
writeWheel $::outDir/wheel_mirrored.txt -1
proc wheelOn {file args} {
  wipe
  model BasicBuilder -ndm 3 -ndf 6
  node 1 0.0 0.75 0.0; node 2 1.0 0.75 0.0
  node 10 0.4 0.75 [expr {$::railTop + 0.45}]
  fix 1 1 1 1 1 1 1; fix 2 1 1 1 1 1 1; fix 10 1 1 0 1 1 1
  element WRI 1 10 -rail 1 2 -v 0 -side left -wheel file $file -cant 0 -r0 0.45 -railTop $::railTop \
      -railProfile circle $::R -creep none {*}$args
  timeSeries Linear 1
  pattern Plain 1 1 { load 10 0 0 -5.0e4 0 0 0 }
  constraints Transformation; numberer RCM; system UmfPack
  test NormUnbalance 1e-4 30 0; algorithm Newton; integrator LoadControl 1.0
  analysis Static
  return [analyze 1]
}
assertTrue "wheel file with the flange at y < 0" {[wheelOn $::outDir/wheel_ok.txt] == 0}
expectError "wheel file with the flange on the field side" {wheelOn $::outDir/wheel_mirrored.txt} \
    "*-wheel file '*wheel_mirrored.txt': the flange (30.5 mm above the tread datum, at y = +50.0 mm) is on the field side;*give -fileFlipY*"
assertTrue "the mirrored file with -fileFlipY" {[wheelOn $::outDir/wheel_mirrored.txt -fileFlipY] == 0}
assertClose "same contact either way" [lindex [eleResponse 1 contactPoint] 0] [expr {[wheelOn $::outDir/wheel_ok.txt] == 0 ? [lindex [eleResponse 1 contactPoint] 0] : 1}] 1e-9 1e-12
done
