# gnuplot script written by segrheo compare: run `gnuplot plot.gp` in this directory.
set terminal pngcairo size 640,720 enhanced font 'Sans,11'
set datafile separator ','
set datafile commentschars '#'
set datafile missing 'nan'
set key bottom right
set grid
set ylabel 'y / d_S'
set yrange [0:25]
set title 'fig3a_fT020.yaml against validation_data/dem_mixture_fig3a_fT020/run' noenhanced
set output 'f_L.png'
set xlabel 'f_L (large-grain volume fraction)'
set xrange [0:1]
plot 'prediction.csv' using 2:1 with lines lw 2 lc rgb '#1f5fa8' title 'prediction (rms 0.0856)', 'comparison.csv' using 2:1:(column(3) == column(3) ? 1.96*column(3) : 0) with xerrorbars pt 7 ps 0.6 lc rgb '#c03020' title 'reference (95%)'
set output 'u.png'
set xlabel 'u / sqrt(g d_S)'
set xrange [0:*]
plot 'prediction.csv' using 3:1 with lines lw 2 lc rgb '#1f5fa8' title 'prediction (rms 0.112)', 'comparison.csv' using 6:1:(column(7) == column(7) ? 1.96*column(7) : 0) with xerrorbars pt 7 ps 0.6 lc rgb '#c03020' title 'reference (95%)'
set output 'separation.png'
set key bottom right
set xlabel 't / sqrt(d_S/g)'
set ylabel 'y_L - y_S / d_S'
set xrange [*:*]
set yrange [*:*]
plot 'separation.csv' using 1:3 with lines lw 2 lc rgb '#1f5fa8' title 'prediction (rms 1.04)', 'separation.csv' using 1:2 with points pt 7 ps 0.5 lc rgb '#c03020' title 'reference'
unset output
