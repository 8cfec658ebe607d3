# Work precision of the methods and the peer (gnuplot 5.4, pngcairo). From the repository root:
#   gnuplot bench/plot_methods.gp           (or: gnuplot -e "R='DIR/'" bench/plot_methods.gp)
# reads  bench/results/work_precision_methods.csv, bench/results/work_precision_peer.csv
# writes bench/results/work_precision_methods.png
set datafile separator comma
set datafile columnheaders
if (!exists('R')) R = 'bench/results/'
M = R.'work_precision_methods.csv'
P = R.'work_precision_peer.csv'

set terminal pngcairo size 1600,1000 noenhanced font 'DejaVu Sans,13' linewidth 1.5
set output R.'work_precision_methods.png'
set title "Work precision of the methods, Fig. 2(a) case (cases/fig2a_quadratic.yaml), sg_logmean, uniform grid\n" . \
  "max |f_L - Eq. 7| at the cell centres against the median wall time of one solve (one core)\n" . \
  "lines: N = 25..400 cells (transients at rtol 1e-4); small points: rtol 1e-3, 1e-5, 1e-6"
set xlabel 'median wall time of one solve (ms)'
set ylabel 'max error against Eq. 7 at the cell centres'
set logscale xy
set format y '%.0e'
set xrange [0.08:300]
set yrange [5e-12:2e-3]
set grid xtics ytics mxtics mytics lc rgb '#dddddd'
set key outside right top vertical box opaque spacing 1.2 font ',12'
set arrow 1 from graph 0, first 1e-4 to graph 1, first 1e-4 nohead lc rgb '#444444' dt 2 lw 1.5
set arrow 2 from graph 0, first 1e-5 to graph 1, first 1e-5 nohead lc rgb '#444444' dt 3 lw 1.5

is(m) = strcol(1) eq m
at4(r) = abs(r / 1e-4 - 1) < 1e-6
line(m) = (is(m) && at4($3)) ? 1e3 * $4 : NaN
sline(m) = is(m) ? 1e3 * $4 : NaN
other(m) = (is(m) && $3 == $3 && !at4($3)) ? 1e3 * $4 : NaN
peer_line(x) = at4($2) && strcol(9) eq 'ok' ? 1e3 * $3 : NaN
peer_other(x) = !at4($2) && strcol(9) eq 'ok' ? 1e3 * $3 : NaN

plot \
  M u (line('ida')):6 w lp lc rgb '#999999' pt 6 ps 1.3 t 'IDA, no finish (the transient before)', \
  M u (other('ida')):6 w p lc rgb '#999999' pt 6 ps 0.6 notitle, \
  M u (line('ida+newton')):6 w lp lc rgb '#2ca02c' pt 4 ps 1.3 t 'IDA + Newton finish', \
  M u (other('ida+newton')):6 w p lc rgb '#2ca02c' pt 4 ps 0.6 notitle, \
  M u (line('rodas3+newton')):6 w lp lc rgb '#1f5fb4' pt 7 ps 1.3 t 'RODAS3 + Newton finish (default transient)', \
  M u (is('closed_form') ? 1e3 * $4 : NaN):(1e-11) w p lc rgb '#000000' pt 3 ps 2 t 'closed form, 201 points (exact: drawn at 1e-11)', \
  M u (other('rodas3+newton')):6 w p lc rgb '#1f5fb4' pt 7 ps 0.6 notitle, \
  M u (sline('steady')):6 w lp lc rgb '#d62728' pt 5 ps 1.3 t 'steady (Newton)', \
  M u (sline('steady+richardson')):6 w lp lc rgb '#9467bd' pt 9 ps 1.3 t 'steady + Richardson (N and 3N)', \
  P u (peer_line(0)):5 w lp lc rgb '#ff7f0e' pt 11 ps 1.3 dt 2 t 'peer: scipy solve_ivp BDF, banded sparsity', \
  P u (peer_other(0)):5 w p lc rgb '#ff7f0e' pt 11 ps 0.6 notitle
unset output
