# One BP network per wheel side from the vehicle's own CTS samples (all four wheelsets),
# for examples/vehicle/compare_cts_bpts.
#   wrisees train_vehicle.tcl outDir ?maxEpochs=500? ?variant=own?
# variant own: stiffness and damping (the paper's), written to net.own.left|right;
#         exact: stiffness only (-outputs K), for -damping exact, trained for all maxEpochs
#         (-targetMSE 0), written to net.exact.left|right;
#         tread: exact on the states whose patches are at most 0.15 rad steep (the element takes
#         the CTS at flange states; docs/wri-element.md §BPTS), written to net.tread.left|right.
set out [lindex $argv 0]
set epochs [expr {$argc > 1 ? [lindex $argv 1] : 500}]
set variant [expr {$argc > 2 ? [lindex $argv 2] : "own"}]
switch -- $variant {
  own { set opts {} }
  exact { set opts {-outputs K -targetMSE 0} }
  tread { set opts {-outputs K -targetMSE 0 -maxContactAngle 0.15} }
  default { error "train_vehicle.tcl: variant must be own, exact or tread, got '$variant'" }
}
set fh [open $out/training.$variant.txt w]
foreach side {left right} {
  set files [lmap w {1 2 3 4} { set f $out/samples.w$w.$side }]
  set r [wriTrain -samples {*}$files -out $out/net.$variant.$side -hidden 20 -groups 12 \
      -maxEpochs $epochs -validation 0.15 -seed 1 -layout virtual {*}$opts]
  puts $fh [list $side $r]
}
close $fh
