# gnuplot -e "in='docs/results/contact_geometry.csv'; out='docs/results/contact_geometry.png'" tools/plot_contact_geometry.gp
set datafile separator ','
set terminal pngcairo size 1200,900 font 'Sans,11'
set output out
set multiplot layout 2,2 title 'S1002 / UIC60 1:40, gauge 1435 mm, flange backs 1360 mm, r0 = 460 mm (rigid wheelset)'
set grid
set xlabel 'lateral displacement y [mm]'
set ylabel 'rolling radius difference r_L - r_R [mm]'
plot in every ::2 using 1:2 with lines lw 2 title 'Δr'
set ylabel 'contact angle [rad]'
plot in every ::2 using 1:5 with lines lw 2 title 'left', '' every ::2 using 1:6 with lines lw 2 title 'right'
set ylabel 'contact position on the wheel s [mm]'
plot in every ::2 using 1:7 with lines lw 2 title 'left', '' every ::2 using 1:8 with lines lw 2 title 'right'
set ylabel 'equivalent conicity tan γ_e'
set xlabel 'amplitude ŷ [mm]'
plot in.'.conicity' every ::1 using 1:2 with linespoints lw 2 pt 7 title 'EN 15302 (kinematic)'
unset multiplot
