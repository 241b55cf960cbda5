# The plugin's element layouts in OpenSees on the wheelset example (docs/opensees-plugin.md §4):
# coupled node pairs of the element graph at the end and time per step.
#
#   LD_LIBRARY_PATH=build OpenSees bench/opensees_wri_layout.tcl window|segments|all ?nSteps? ?outDir? ?system?
#
# window: one element over the wheel and a window of rail segments moved with the contact (the
# default layout); segments: one element per rail segment sharing one contact state; all: one
# element over the wheel and every rail node (the naive layout). system: the transient's
# (default WRIUmfPack; OpenSees' UmfPack cannot follow the window, §4).
set layout [expr {$argc > 0 ? [lindex $argv 0] : "window"}]
set nSteps [expr {$argc > 1 ? [lindex $argv 1] : 20}]
set outDir [expr {$argc > 2 ? [lindex $argv 2] : "results/opensees_layout_$layout"}]
set system [expr {$argc > 3 ? [lindex $argv 3] : "WRIUmfPack"}]
if {$layout ni {window segments all}} { error "opensees_wri_layout: layout must be window, segments or all, got '$layout'" }
set here [file dirname [info script]]
set t0 [clock milliseconds]
set argv [list CTS $nSteps $outDir 0.6 "" [list -connect $layout] [list -opsSystem $system]]
set argc [llength $argv]
source [file join $here .. examples wheelset wheelset.tcl]
set total [expr {([clock milliseconds] - $t0) / 1000.0}]
# Coupled node pairs (6 x 6 blocks of the assembled matrix, before the constraint handler
# condenses the rigid links): every pair of nodes that share an element.
foreach e [getEleTags] {
  set nodes [eleNodes $e]
  foreach a $nodes { foreach b $nodes { set P($a,$b) 1 } }
}
set pairs [array size P]
puts [format "layout %s: %d elements, %d coupled node pairs (%d block entries), setup + static stage %.1f s, transient %d steps %.1f s = %.1f ms per step (%.2f iterations per step)" \
    $layout [llength [getEleTags]] $pairs [expr {36 * $pairs}] [expr {$total - $wall}] $done $wall \
    [expr {1000.0 * $wall / max(1, $done)}] [expr {double($iters) / max(1, $done)}]]
