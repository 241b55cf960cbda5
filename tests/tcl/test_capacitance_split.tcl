# Six wheelsets (twelve WRI elements, m = 216, capacitance order 108 > 72) rolling over a
# two-span bridge: the capacitance matrix is split at a separator of the linear part's graph
# (docs/fe-core.md §5f: a cross-section of rails and girder between the third and the fourth
# wheelset; G's off-diagonal block through it is X[J_a, I] X[I, I]⁻¹ X[I, J_b] exactly) and the
# run gives the same histories and Newton iteration counts as one dense LU of the whole
# capacitance matrix (`-denseCapacitance`) and as a full refactorisation per iteration
# (`-fullFactor`). The wheels cross rail nodes, so J and the separators' gathered rows change.
# Then the same with the third and fourth axles joined by a linear link (as a bogie frame or a
# car body would): the two groups are then also connected through the wheelsets, and the
# separator must hold a node of that connection besides the bridge's cross-section.
source testlib.tcl
source wheelsets_on_bridge.tcl

set nW 6
proc run {sysOpts nSteps {coupled 0}} {
  global nW
  set link {uniaxialMaterial Elastic 99 1.0e6 1.0e3; element twoNodeLink 990000 120 130 -mat 99 99 99 -dir 1 2 3}
  return [wheelsetsOnBridge $nW $sysOpts $nSteps [expr {$coupled ? $link : {}}]]
}

set nSteps 120
lassign [run "" $nSteps] h st
lassign [run -denseCapacitance $nSteps] hd dst
lassign [run -fullFactor $nSteps] ref refSt
compareHistories "six wheelsets, split" $h $hd -denseCapacitance
compareHistories "six wheelsets, split" $h $ref -fullFactor
foreach s [list $dst $refSt] label {-denseCapacitance -fullFactor} {
  assertTrue "same Newton iterations as $label ([dict get $st iterations] vs [dict get $s iterations])" \
      {[dict get $st iterations] == [dict get $s iterations]}
}
assertTrue "capacitance order 108 ([dict get $st capacitanceSize])" {[dict get $st capacitanceSize] == 108}
# Every transient formation split in two, at one separator of one level: the rails' two nodes
# and the girder's (3 × 6 equations; with the Transformation handler the slab nodes are the
# girder's).
assertTrue "two dense leaves ([dict get $st capacitanceLeaves])" {[dict get $st capacitanceLeaves] == 2}
assertTrue "separator of the bridge's level ([dict get $st separatorEquations])" \
    {[dict get $st separatorEquations] > 0 && [dict get $st separatorEquations] <= 48}
assertTrue "every formation split ([dict get $st hierarchicalFormations] of [dict get $st lowRankFormations])" \
    {[dict get $st hierarchicalFormations] == [dict get $st lowRankFormations]}
assertTrue "the wheels cross rail nodes ([dict get $st columnSolves] columns)" \
    {[dict get $st columnSolves] > [dict get $st lowRankEquations] + [dict get $st separatorEquations]}
assertTrue "-denseCapacitance: one LU ([dict get $dst capacitanceLeaves])" \
    {[dict get $dst capacitanceLeaves] == 1 && [dict get $dst hierarchicalFormations] == 0}
# The static stage (wheels held only by their contacts: the shifted split, whose −δ I enters
# by element next to each element's block) is split too; -denseCapacitance's is not.
set sst $staticStats()
set dsst $staticStats(-denseCapacitance)
assertTrue "static: shifted and split ([dict get $sst shiftedFactorizations], [dict get $sst hierarchicalFormations])" \
    {[dict get $sst shiftedFactorizations] >= 1 && [dict get $sst hierarchicalFormations] == [dict get $sst lowRankFormations]}
assertTrue "static: the same Newton iterations as one LU ([dict get $sst iterations] vs [dict get $dsst iterations])" \
    {[dict get $sst iterations] == [dict get $dsst iterations] && [dict get $dsst hierarchicalFormations] == 0}
assertTrue "static: low-rank path ([dict get $sst factorizations] full)" {[dict get $sst factorizations] == 0}

lassign [run "" $nSteps 1] hc stc
lassign [run -denseCapacitance $nSteps 1] hcd stcd
compareHistories "six wheelsets, two axles linked, split" $hc $hcd -denseCapacitance
assertTrue "linked: same Newton iterations ([dict get $stc iterations] vs [dict get $stcd iterations])" \
    {[dict get $stc iterations] == [dict get $stcd iterations]}
assertTrue "linked: the link changes the motion" {$hc ne $h}
assertTrue "linked: two leaves ([dict get $stc capacitanceLeaves])" {[dict get $stc capacitanceLeaves] == 2}
# The bridge's cross-section and one of the link's axle nodes (its free equations, at most 6).
set extra [expr {[dict get $stc separatorEquations] - [dict get $st separatorEquations]}]
assertTrue "linked: the separator holds an axle node too (+$extra equations)" {$extra >= 1 && $extra <= 6}
done
