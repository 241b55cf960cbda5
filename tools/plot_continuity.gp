# gnuplot -e "csv='docs/results/contact-robustness/paths.csv'; before='docs/results/contact-robustness/paths_before.csv'; out='docs/results/contact-robustness/paths.png'" tools/plot_continuity.gp
# The continuity scan's per-path result (tools/wri_continuity_scan paths): the largest step of
# each path against its neighbours' median, sorted, one curve per start regime; 10x is the
# limit. `before`: the same scan of the kernel before the robust-contact work (grey).
set terminal pngcairo size 1000,600 font 'Sans,11'
set output out
set title 'WRI kernel continuity: 1000 random paths, 400 steps of 1 um / 1 urad each (S1002 / UIC60 1:40)'
set xlabel 'paths of the start regime, sorted'
set ylabel 'largest |dR| / median of neighbouring steps'
set logscale y
set yrange [0.5:1000]
set grid
set key top left
names = "tread flange-root flange two-point near-lift-off"
plot for [r=0:4] sprintf("< awk '$2==%d {print $5}' %s | sort -g", r, before) using 0:1 with lines lc rgb 'gray60' \
       title (r == 0 ? 'kernel before (point patches), each regime' : ''), \
     for [r=0:4] sprintf("< awk '$2==%d {print $5}' %s | sort -g", r, csv) using 0:1 with linespoints pt 7 ps 0.4 title word(names, r+1), \
     10 with lines lw 2 dt 2 lc rgb 'red' title 'jump limit (10x)'
