# gnuplot -e "old='results/wheelset_axle_plane'; new='results/wheelset_CTS'; out='docs/results/wheelset_3d_search.png'" tools/plot_wheelset_search.gp
# The wheelset run (CTS) with the axle-plane contact search and with the 3D search (docs/contact-theory.md §3.5).
set terminal pngcairo size 1200,900 font 'Sans,11'
set output out
set multiplot layout 2,1 title 'Single wheelset, 20 m/s, CTS: axle-plane vs 3D contact search'
set grid
set xlabel 'time [s]'
set ylabel 'left wheel lateral displacement [mm]'
plot old.'/left_wheel_disp.out' using 1:($2*1e3) with lines lw 1 dt 2 title 'axle-plane search', \
     new.'/left_wheel_disp.out' using 1:($2*1e3) with lines lw 2 title '3D search (lead)'
set ylabel 'right wheel normal forces [kN]'
plot old.'/contact_right.out' using 1:($2*1e-3) with lines lw 1 dt 2 title 'axle-plane: patch 1', \
     new.'/contact_right.out' using 1:($2*1e-3) with lines lw 2 title '3D: patch 1', \
     old.'/contact_right.out' using 1:($6*1e-3) with lines lw 1 dt 3 title 'axle-plane: patch 2', \
     new.'/contact_right.out' using 1:($6*1e-3) with lines lw 1 title '3D: patch 2'
unset multiplot
