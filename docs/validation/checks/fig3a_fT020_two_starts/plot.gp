# gnuplot script written by segrheo compare: run `gnuplot plot.gp` in this directory.
set terminal pngcairo size 640,720 enhanced font 'Sans,11'
set datafile separator ','
set datafile commentschars '#'
set datafile missing 'nan'
set key top left
set grid
set ylabel 'y / d_S'
set yrange [0:26.1441]
set title 'b - a: dem_mixture_fig3a_fT020_presegregated/run - dem_mixture_fig3a_fT020/run' noenhanced
set output 'f_L.png'
set xlabel 'f_L (large-grain volume fraction)'
set xrange [0:1]
plot 'agreement.csv' using 2:1:(column(3) == column(3) ? 1.96*column(3) : 0) with xerrorbars pt 7 ps 0.7 lc rgb '#1f5fa8' title 'a: dem_mixture_fig3a_fT020/run' noenhanced, 'agreement.csv' using 4:1:(column(5) == column(5) ? 1.96*column(5) : 0) with xerrorbars pt 7 ps 0.45 lc rgb '#c03020' title 'b: dem_mixture_fig3a_fT020_presegregated/run (rms 0.036)' noenhanced
set output 'u.png'
set xlabel 'u / sqrt(g d_S)'
set xrange [0:*]
plot 'agreement.csv' using 8:1:(column(9) == column(9) ? 1.96*column(9) : 0) with xerrorbars pt 7 ps 0.7 lc rgb '#1f5fa8' title 'a: dem_mixture_fig3a_fT020/run' noenhanced, 'agreement.csv' using 10:1:(column(11) == column(11) ? 1.96*column(11) : 0) with xerrorbars pt 7 ps 0.45 lc rgb '#c03020' title 'b: dem_mixture_fig3a_fT020_presegregated/run (rms 0.176)' noenhanced
unset output
