# Stage bookkeeping: loadConst -time, setTime, remove loadPattern (a settlement's own pattern,
# with its sp) between stages, getTime and reactions in the output; a 2D continuous beam.
# (OpenSees' `remove sp node dof pattern` finds a pattern's sp but removes nothing, and its
# UmfPack fails when a stage changes the number of equations: BandGeneral here;
# docs/compatibility.md.)
set out [lindex $argv 0]; file mkdir $out
wipe
model basic -ndm 2 -ndf 3
for {set i 0} {$i <= 8} {incr i} { node [expr {$i + 1}] [expr {1.5 * $i}] 0.0 }
fix 1 1 1 0; fix 5 0 1 0; fix 9 0 1 0
geomTransf Linear 1
for {set i 1} {$i <= 8} {incr i} { element elasticBeamColumn $i $i [expr {$i + 1}] 0.04 2.0e11 3.0e-4 1 }
timeSeries Linear 1
pattern Plain 1 1 { load 3 0.0 -1.0e4 0.0 }
pattern Plain 3 1 { sp 7 2 -0.002 }
constraints Transformation; numberer RCM; system BandGeneral
test NormDispIncr 1e-12 10; algorithm Newton; integrator LoadControl 0.5
analysis Static
analyze 2
set f [open $out/stages.out w]
puts $f "[getTime] [nodeDisp 3 2] [nodeDisp 7 2]"
loadConst -time 10.0
puts $f "[getTime]"
remove loadPattern 3
pattern Plain 2 Linear { load 7 0.0 -2.0e4 0.0 }
analyze 2
puts $f "[getTime] [nodeDisp 3 2] [nodeDisp 7 2]"
reactions
foreach n {1 5 9} { puts $f [nodeReaction $n] }
setTime 0.0
remove loadPattern 2
analyze 1
puts $f "[getTime] [nodeDisp 3 2] [nodeDisp 7 2]"
close $f
