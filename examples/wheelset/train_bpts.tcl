# Train one BP network per wheel from the samples of compare_cts_bpts.
#   wrisees train_bpts.tcl outDir maxEpochs variant
# variant: nodal (the paper's 36 inputs), nodal37 (with the local coordinate xi), virtual
# (the virtual-rail-node layout, docs/wri-element.md §BPTS), or robust (nodal with the outputs
# scaled by their 2 % quantiles instead of min-max), or exact (the virtual layout's stiffness
# only, -outputs K, for -damping exact; trained for all maxEpochs, -targetMSE 0, since the
# paper's stop at a normalised MSE of 1e-3 ends the flange-heavy left wheel's groups after
# 20-700 iterations), or tread (exact, trained on the states whose patches are all at most
# 0.15 rad steep: tread contact; the element takes the CTS at flange-root and flange states,
# docs/wri-element.md §BPTS "Tread networks").
set out [lindex $argv 0]
set epochs [expr {$argc > 1 ? [lindex $argv 1] : 300}]
set variant [expr {$argc > 2 ? [lindex $argv 2] : "nodal"}]
switch -- $variant {
  nodal { set opts {-inputs 36} }
  robust { set opts {-inputs 36 -outputQuantile 0.02} }
  nodal37 { set opts {-inputs 37} }
  virtual { set opts {-layout virtual} }
  exact { set opts {-layout virtual -outputs K -targetMSE 0} }
  tread { set opts {-layout virtual -outputs K -targetMSE 0 -maxContactAngle 0.15} }
  default { error "train_bpts.tcl: variant must be nodal, nodal37, virtual, robust, exact or tread, got '$variant'" }
}
set fh [open $out/training.$variant.txt w]
foreach side {left right} {
  set r [wriTrain -samples $out/samples.$side -out $out/net.$variant.$side -hidden 20 -groups 12 \
      -maxEpochs $epochs -validation 0.15 -seed 1 {*}$opts]
  puts $fh [list $side $r]
  wriPredict -samples $out/samples.$side -bp $out/net.$variant.$side -out $out/predict.$variant.$side.txt -every 50
}
close $fh
