# Train one BP network per wheel from the samples of compare_cts_bpts (args: outDir maxEpochs).
set out [lindex $argv 0]
set epochs [expr {$argc > 1 ? [lindex $argv 1] : 500}]
set fh [open $out/training.txt w]
foreach side {left right} {
  set t0 [clock milliseconds]
  set r [wriTrain -samples $out/samples.$side -out $out/net.$side -hidden 20 -groups 12 \
      -maxEpochs $epochs -validation 0.15 -seed 1]
  dict set r seconds [expr {([clock milliseconds] - $t0) / 1000.0}]
  puts $fh [list $side $r]
  wriPredict -samples $out/samples.$side -bp $out/net.$side -out $out/predict.$side.txt -every 50
}
close $fh
