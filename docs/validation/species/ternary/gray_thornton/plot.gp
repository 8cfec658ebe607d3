# gnuplot script written by segrheo compare: run `gnuplot plot.gp` in this directory.
set terminal pngcairo size 640,720 enhanced font 'Sans,11'
set datafile separator ','
set datafile commentschars '#'
set datafile missing 'nan'
set key bottom right
set grid
set ylabel 'y / d_S'
set yrange [0:25]
set title 'fit of cases/ternary_gray_thornton.yaml to validation_data/dem_mixture_ternary/run' noenhanced
set output 'f_L.png'
set xlabel 'f_L (large-grain volume fraction)'
set xrange [0:1]
plot 'prediction.csv' using 2:1 with lines lw 2 lc rgb '#1f5fa8' title 'prediction (rms 0.054)', 'comparison.csv' using 2:1:(column(3) == column(3) ? 1.96*column(3) : 0) with xerrorbars pt 7 ps 0.6 lc rgb '#c03020' title 'reference (95%)'
set output 'u.png'
set xlabel 'u / sqrt(g d_S)'
set xrange [0:*]
plot 'prediction.csv' using 3:1 with lines lw 2 lc rgb '#1f5fa8' title 'prediction (rms 0.527)', 'comparison.csv' using 6:1:(column(7) == column(7) ? 1.96*column(7) : 0) with xerrorbars pt 7 ps 0.6 lc rgb '#c03020' title 'reference (95%)'
set output 'f_species.png'
set xlabel 'f (volume fraction of each species)'
set xrange [0:1]
set key below maxrows 3 noenhanced
plot 'prediction.csv' using 8:1 with lines lw 2 lc rgb '#1f5fa8' title 'small: prediction (rms 0.0616)', 'comparison.csv' using 12:1:(column(13) == column(13) ? 1.96*column(13) : 0) with xerrorbars pt 7 ps 0.5 lc rgb '#1f5fa8' title 'small: reference (95%)', 'prediction.csv' using 9:1 with lines lw 2 lc rgb '#c03020' title 'medium: prediction (rms 0.0714)', 'comparison.csv' using 16:1:(column(17) == column(17) ? 1.96*column(17) : 0) with xerrorbars pt 7 ps 0.5 lc rgb '#c03020' title 'medium: reference (95%)', 'prediction.csv' using 10:1 with lines lw 2 lc rgb '#2a8a3a' title 'large: prediction (rms 0.054)', 'comparison.csv' using 20:1:(column(21) == column(21) ? 1.96*column(21) : 0) with xerrorbars pt 7 ps 0.5 lc rgb '#2a8a3a' title 'large: reference (95%)'
set key default
set key bottom right
set output 'separation.png'
set key bottom right
set xlabel 't / sqrt(d_S/g)'
set ylabel 'y_L - y_S / d_S'
set xrange [*:*]
set yrange [*:*]
plot 'separation.csv' using 1:3 with lines lw 2 lc rgb '#1f5fa8' title 'prediction (rms 1.85)', 'separation.csv' using 1:2 with points pt 7 ps 0.5 lc rgb '#c03020' title 'reference'
set output 'separation_pairs.png'
set ylabel 'y_{upper} - y_{lower} / d_S'
set key inside bottom right noenhanced
plot 'separation.csv' using 1:5 with lines lw 2 lc rgb '#1f5fa8' title 'medium - small: prediction (rms 1.09)', 'separation.csv' using 1:4 with points pt 7 ps 0.4 lc rgb '#1f5fa8' title 'medium - small: reference', 'separation.csv' using 1:7 with lines lw 2 lc rgb '#c03020' title 'large - medium: prediction (rms 0.917)', 'separation.csv' using 1:6 with points pt 7 ps 0.4 lc rgb '#c03020' title 'large - medium: reference'
set key enhanced
unset output
