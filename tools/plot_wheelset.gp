# gnuplot -e "cts='results/wheelset_CTS'; pert='results/wheelset_perturb'; out='docs/results/wheelset.png'" tools/plot_wheelset.gp
set terminal pngcairo size 1200,800 font 'Sans,11'
set output out
set multiplot layout 2,1 title 'Single wheelset over the seven-span bridge, 20 m/s (S1002/UIC60 1:40, Polach)'
set grid
set xlabel 'time [s]'
set ylabel 'left wheel lateral displacement [mm]'
plot cts.'/left_wheel_disp.out' using 1:($2*1e3) with lines lw 2 title 'CTS', \
     pert.'/left_wheel_disp.out' using 1:($2*1e3) with lines lw 1 dt 2 title 'perturbation'
set ylabel 'left wheel lateral acceleration [m/s^2]'
plot cts.'/left_wheel_accel.out' using 1:2 with lines lw 2 title 'CTS', \
     pert.'/left_wheel_accel.out' using 1:2 with lines lw 1 dt 2 title 'perturbation'
unset multiplot
