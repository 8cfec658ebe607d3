# written by scripts/validation_report.py: every flux model on fig2b_23deg
set terminal pngcairo size 640,720 enhanced font 'Sans,11'
set datafile separator ','
set datafile commentschars '#'
set datafile missing 'nan'
set key bottom right
set grid
set ylabel 'y / d_S'
set xlabel 'f_L (large-grain volume fraction)'
set xrange [0:1]
set yrange [0:*]
set title 'fig2b_23deg: flux models against the DEM' noenhanced
set output 'f_L.png'
plot '../calibrated/prediction.csv' using 2:1 with lines lw 2 lc rgb '#1f5fa8' title 'force-based, no fit' noenhanced, '../fit_k/prediction.csv' using 2:1 with lines lw 2 lc rgb '#6baed6' title 'force-based, best k' noenhanced, '../percolation/fit/prediction.csv' using 2:1 with lines lw 2 lc rgb '#2ca02c' title 'percolation (Fan et al.), fitted' noenhanced, '../gray_thornton/fit/prediction.csv' using 2:1 with lines lw 2 lc rgb '#9467bd' title 'Gray & Thornton, fitted' noenhanced, '../gajjar_gray/fit/prediction.csv' using 2:1 with lines lw 2 lc rgb '#ff7f0e' title 'Gajjar & Gray, fitted' noenhanced, '../two_term/fit/prediction.csv' using 2:1 with lines lw 2 lc rgb '#8c564b' title 'two-term (Jones et al.), fitted' noenhanced, '../calibrated/comparison.csv' using 2:1:(column(3) == column(3) ? 1.96*column(3) : 0) with xerrorbars pt 7 ps 0.6 lc rgb '#c03020' title 'DEM (95%)' noenhanced
unset output
