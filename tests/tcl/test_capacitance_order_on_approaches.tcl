# Six wheelsets (capacitance order 108 > 72: split in two) standing on the approach rails before
# and after a two-span bridge. On an approach the two rails are joined only through the deck,
# so the linear part's graph has four branches, and its level structure (distances from one
# end) runs backwards along the branch beside its root: until 2026-12-25 the elements were ordered
# by those levels, which put a left wheel and the right wheel of its axle at opposite ends of the
# order on one side of the bridge, and the split then needed separators of ~40 equations instead
# of the rails' cross-section (an eight-car train leaving the bridge: 126 → 290 separator
# equations, 10 → 20 ms a step). Ordered along the model's principal axis (docs/fe-core.md §5f),
# either side splits between the third and the fourth wheelset at the two rail nodes there
# (12 equations), with the histories and Newton iterations of one dense LU.
source testlib.tcl
source wheelsets_on_bridge.tcl

set nW 6
set nSteps 60
set L [expr {2 * 32.6}]
foreach side {before after} x0 [list -17.0 [expr {$L + 2.0}]] {
  lassign [wheelsetsOnBridge $nW "" $nSteps {} 20.0 $x0] h st
  lassign [wheelsetsOnBridge $nW -denseCapacitance $nSteps {} 20.0 $x0] hd dst
  compareHistories "six wheelsets $side the bridge, split" $h $hd -denseCapacitance
  assertTrue "$side: same Newton iterations as one LU ([dict get $st iterations] vs [dict get $dst iterations])" \
      {[dict get $st iterations] == [dict get $dst iterations]}
  assertTrue "$side: two dense leaves ([dict get $st capacitanceLeaves])" {[dict get $st capacitanceLeaves] == 2}
  assertTrue "$side: every formation split ([dict get $st hierarchicalFormations] of [dict get $st lowRankFormations])" \
      {[dict get $st hierarchicalFormations] == [dict get $st lowRankFormations]}
  assertTrue "$side: the separator is the rails' cross-section ([dict get $st separatorEquations] equations, 12 expected)" \
      {[dict get $st separatorEquations] == 12}
}
done
