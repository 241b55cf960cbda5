# One BP network per wheel side from the vehicle's own CTS samples (all four wheelsets),
# for examples/vehicle/compare_cts_bpts.
#   wrisees train_vehicle.tcl outDir ?maxEpochs=500?
set out [lindex $argv 0]
set epochs [expr {$argc > 1 ? [lindex $argv 1] : 500}]
set fh [open $out/training.own.txt w]
foreach side {left right} {
  set files [lmap w {1 2 3 4} { set f $out/samples.w$w.$side }]
  set r [wriTrain -samples {*}$files -out $out/net.own.$side -hidden 20 -groups 12 \
      -maxEpochs $epochs -validation 0.15 -seed 1 -layout virtual]
  puts $fh [list $side $r]
}
close $fh
