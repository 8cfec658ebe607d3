# Charts of the benchmark results (gnuplot 5.4, pngcairo). Run from the repository root:
#   gnuplot bench/plot.gp                   (or: gnuplot -e "R='DIR/'" bench/plot.gp)
# reads  bench/results/work_precision.csv, stability_explicit.csv, stability_explicit_limits.csv,
#        stability_schemes.csv
# writes bench/results/work_precision.png, bench/results/stability_map.png
# bench/run.sh builds, runs both programs and then this script.

set datafile separator comma
set datafile columnheaders
if (!exists('R')) R = 'bench/results/'

# ----------------------------------------------------------------- work precision
# The lines connect N = 25..400 at the default rtol of segrheo::SolverSettings, which the
# header of work_precision.csv records ("# default method (...): ..., rtol X"); 1e-4 if absent.
rtol_text = system("sed -n 's/^# default method.*rtol \\([0-9.eE+-]*\\).*$/\\1/p' " . \
                   R . 'work_precision.csv')
DEF_RTOL = strlen(rtol_text) > 0 ? real(rtol_text) : 1e-4
DEF_RTOL_TEXT = gprintf('%.0e', DEF_RTOL)
OTHER_RTOLS = 'the other rtols of 1e-4..1e-7'

schemes = 'sg_logmean sg_harmonic upwind central'
grids = 'uniform clustered'
colours = '#1f5fb4 #2ca02c #d62728 #9467bd'
sch(k) = word(schemes, k / 2 + 1)
grd(k) = word(grids, k % 2 + 1)
col(k) = word(colours, k / 2 + 1)

set terminal pngcairo size 1600,1000 noenhanced font 'DejaVu Sans,13' linewidth 1.5
set output R.'work_precision.png'
set title "Work precision, Fig. 2(a) case: well-mixed start to the detected steady state\n" . \
  "max |f_L - Eq. 7| against the median wall time of solve_case (one core)\n" . \
  sprintf("lines: N = 25..400 cells at the default rtol %s; small points: %s", \
          DEF_RTOL_TEXT, OTHER_RTOLS)
set xlabel 'median wall time of solve_case (ms)'
set ylabel 'max error against Eq. 7 at the cell centres'
set logscale xy
set format y '%.0e'
set xrange [1:500]
set yrange [3e-6:0.2]
set grid xtics ytics mxtics mytics lc rgb '#dddddd'
set key outside right top vertical box opaque spacing 1.2 font ',12'

is(s, g) = strcol(1) eq s && strcol(2) eq g
at(r) = abs($4 / r - 1) < 1e-6
ms(s, g) = (is(s, g) && at(DEF_RTOL)) ? 1e3 * $5 : NaN
other(s, g) = (is(s, g) && !at(DEF_RTOL)) ? 1e3 * $5 : NaN
failed(x) = strcol(9) ne 'ok' ? 1e3 * $5 : NaN
isdef(x) = is('sg_logmean', 'uniform') && at(DEF_RTOL) && $3 == 100 ? 1e3 * $5 : NaN
lab(x) = is('sg_logmean', 'uniform') && at(DEF_RTOL) ? 1e3 * $5 : NaN

set arrow 1 from graph 0, first 1e-4 to graph 1, first 1e-4 nohead lc rgb '#444444' dt 2 lw 1.5
set arrow 2 from first 20, graph 0 to first 20, graph 1 nohead lc rgb '#444444' dt 2 lw 1.5
set label 1 'target: max error 1e-4' at graph 0.01, first 1.25e-4 left tc rgb '#444444'
set label 2 'target: 20 ms' at first 21, graph 0.97 left tc rgb '#444444'

f = R.'work_precision.csv'
plot \
  for [k = 0:7] f u (ms(sch(k), grd(k))):7 w lp lc rgb col(k) pt (k % 2 ? 4 : 7) ps 1.3 \
    dt 1 + k % 2 t sprintf('%s, %s%s', sch(k), grd(k), k == 0 ? ' (default)' : ''), \
  for [k = 0:7] f u (other(sch(k), grd(k))):7 w p lc rgb col(k) pt (k % 2 ? 4 : 7) ps 0.6 \
    notitle, \
  f u (failed(0)):7 w p lc rgb 'black' pt 2 ps 1.8 lw 1.5 \
    t 'failed: status not ok', \
  f u (isdef(0)):7 w p lc rgb 'black' pt 6 ps 3.2 lw 2 \
    t sprintf('default: sg_logmean, uniform, 100 cells, rtol %s', DEF_RTOL_TEXT), \
  f u (lab(0)):7:(sprintf('N=%d', $3)) w labels offset 0,1.3 tc rgb word(colours, 1) notitle

unset arrow; unset label
unset logscale; unset format; unset title
set output

# ----------------------------------------------------------------- stability map
set terminal pngcairo size 1800,1300 noenhanced font 'DejaVu Sans,13' linewidth 1.5
set output R.'stability_map.png'
set multiplot title "Stability map, Fig. 2(a) case (uniform grid, well-mixed start)" font ',16'

# (a) explicit SSP-RK2: dt against N (the tall panel on the left)
set size 0.5, 0.96
set origin 0.0, 0.0
set title "(a) explicit SSP-RK2 (sg_logmean fluxes): 200 time units, >= 2000 steps\n" . \
  "markers: runs; lines: observed limit (bisected) and estimates"
set logscale xy
set xlabel 'cells N'
set ylabel 'time step dt  (sqrt(d_S/g))'
set xrange [7:560]
set yrange [0.001:1500]
set format y '%g'
set grid xtics ytics mxtics mytics lc rgb '#dddddd'
set key inside bottom left vertical box opaque spacing 1.05 font ',12'
e = R.'stability_explicit.csv'
l = R.'stability_explicit_limits.csv'
st(s) = strcol(7) eq s ? $3 : NaN
plot \
  e u 1:(st('stable')) w p pt 7 ps 1.1 lc rgb '#2ca02c' t 'stable: 0 <= f <= 1 (to 1e-6)', \
  e u 1:(st('out_of_bounds')) w p pt 9 ps 1.4 lc rgb '#ff7f0e' t 'out of bounds, no blow-up', \
  e u 1:(st('unstable')) w p pt 2 ps 1.1 lc rgb '#d62728' t 'unstable (blew up)', \
  l u 1:3 w lp pt 5 ps 1.2 lw 2.5 lc rgb 'black' t 'observed limit dt_max(N) (stays bounded)', \
  l u 1:5 w l lw 2 dt 2 lc rgb '#1f5fb4' t 'dt_D = min dy^2/(2D), steady state', \
  l u 1:7 w l lw 2 dt 3 lc rgb '#1f5fb4' t 'dt_D at the well-mixed start', \
  l u 1:6 w l lw 2 dt 4 lc rgb '#9467bd' t 'dt_A = min dy/|v_L|, steady state', \
  l u 1:10 w l lw 2 dt 1 lc rgb '#8c564b' t 'dt_eig: linear RK2 limit, well-mixed start', \
  l u 1:9 w l lw 1.5 dt 5 lc rgb '#7f7f7f' \
    t 'dt_eig at the steady state (stiff near-full top cells)'

# (b), (c) the schemes with IDA: status against the cell Peclet number
s = R.'stability_schemes.csv'
statuses = 'bounded oscillating out_of_bounds not_steady ida_failure'
status_titles = "'bounded, monotone' 'oscillating (non-monotone)' " . \
                "'out of bounds during the run' 'not steady' 'IDA failure'"
status_colours = '#2ca02c #ff7f0e #d62728 #7f7f7f #000000'
status_points = '7 9 2 4 3'
set ytics ('sg_logmean' 4, 'sg_harmonic' 3, 'upwind' 2, 'central' 1)
set yrange [0.5:5.5]
set logscale x
unset logscale y
set format x '%g'
set grid xtics mxtics noytics
set ylabel ''
sy(name) = name eq 'sg_logmean' ? 4 : name eq 'sg_harmonic' ? 3 : name eq 'upwind' ? 2 : 1
jit(b) = 0.28 * log(b / 0.042) / log(32.0)  # rows spread by b
ypos(x) = sy(strcol(1)) + jit($2)
pe_own(x) = valid(5) ? $5 : $8  # this run's steady state, else the sg_logmean one
sel(k, x) = strcol(11) eq word(statuses, k) ? x : NaN
set key inside top center horizontal box opaque font ',12' maxrows 2 width -1

set size 0.5, 0.48
set origin 0.5, 0.48
set title "(b) IDA, each scheme: N = 8..400, b = 0.0105..0.336 (rows spread by b)\n" . \
  "x: Pe = max |v_L| dy / D over the interior faces of the steady state"
set xlabel 'max cell Peclet number of the steady state, |v_L| dy / D'
set xrange [0.004:40]
plot for [k = 1:5] s u (sel(k, pe_own(0))):(ypos(0)) w p pt (word(status_points, k) + 0) ps 1.2 \
  lc rgb word(status_colours, k) t word(status_titles, k)

set size 0.5, 0.48
set origin 0.5, 0.0
set title "(c) the same runs against the characteristic cell Peclet number |d(f v_L)/df| dy/D\n" . \
  "of the sg_logmean steady state (largest at the top face, nearly independent of N)"
set xlabel 'max characteristic cell Peclet number |d(f v_L)/df| dy / D'
set xrange [0.1:40]
set arrow 3 from first 2, graph 0 to first 2, graph 1 nohead lc rgb '#444444' dt 2 lw 1.5
set label 3 'Pe = 2' at first 2.1, graph 0.06 left tc rgb '#444444'
plot for [k = 1:5] s u (sel(k, $9)):(ypos(0)) w p pt (word(status_points, k) + 0) ps 1.2 \
  lc rgb word(status_colours, k) t word(status_titles, k)
unset multiplot
set output
