# Three wheelsets (six WRI elements, m = 108 active equations, capacitance order 6 x 9) rolling
# over a two-span bridge: the low-rank solve with condensed iterations gives the same
# histories and Newton iteration counts as a full refactorisation per iteration
# (`system … -fullFactor`) and as `-fullIterations`. This is the case the one-wheelset tests do
# not reach: more than 48 active equations, so the step's first correction and the pending
# corrections are formed by a solve with the linear part instead of from the cached columns,
# and the wheels cross rail nodes, so the active set (and the gathered G = Z[J, :]) changes
# in place (docs/fe-core.md §5b, §5d).
source testlib.tcl
source wheelsets_on_bridge.tcl

proc run {sysOpts nSteps} { return [wheelsetsOnBridge 3 $sysOpts $nSteps] }

set nSteps 150
lassign [run "" $nSteps] h st
# The static stage: the wheels are held only by their contacts (singular linear part, the
# shifted split of docs/fe-core.md §5b) and take the low-rank path like the transient — a
# badly scaled capacitance matrix (contact blocks as (Q, Wᵀ Q)) once sent every one of its
# formations to the full factorisation without changing any answer.
set sst $staticStats()
assertTrue "static: shifted split ([dict get $sst shiftedFactorizations])" {[dict get $sst shiftedFactorizations] >= 1}
assertTrue "static: low-rank formations ([dict get $sst lowRankFormations])" {[dict get $sst lowRankFormations] >= 10}
assertTrue "static: no full factorisation ([dict get $sst factorizations])" {[dict get $sst factorizations] == 0}
lassign [run -fullFactor $nSteps] ref refSt
lassign [run -fullIterations $nSteps] refI refISt
compareHistories "three wheelsets" $h $ref -fullFactor
compareHistories "three wheelsets" $h $refI -fullIterations
foreach s [list $refSt $refISt] label {-fullFactor -fullIterations} {
  assertTrue "same Newton iterations as $label ([dict get $st iterations] vs [dict get $s iterations])" \
      {[dict get $st iterations] == [dict get $s iterations]}
}
assertTrue "m = 108 active equations ([dict get $st lowRankEquations])" {[dict get $st lowRankEquations] == 108}
assertTrue "capacitance order 54 ([dict get $st capacitanceSize])" {[dict get $st capacitanceSize] == 54}
assertTrue "column combinations formed by solves ([dict get $st combinationSolves])" {[dict get $st combinationSolves] >= $nSteps}
assertTrue "condensed corrections taken ([dict get $st condensedCorrections])" {[dict get $st condensedCorrections] > $nSteps}
# 150 steps of 20 mm over 0.6 m rail elements: the wheels cross rail nodes, whose columns are
# solved beyond the first active set's 108 (the statistics are those of the transient analysis).
assertTrue "columns solved as the wheels move ([dict get $st columnSolves])" {[dict get $st columnSolves] > 108}
assertTrue "-fullFactor used no low-rank formation" {[dict get $refSt lowRankFormations] == 0}
done
