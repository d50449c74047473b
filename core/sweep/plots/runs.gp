# One row per run, the first run of runs.csv on top: IPOPT's CPU time and iterations as bars
# from 0, each value written at its bar's end. Run ids are printed as written (noenhanced: '_'
# is no subscript). runs.dat: index, id, CPU s, iterations, 1 converged / 0 not / -1 no report.
set terminal pngcairo size 1400,%HEIGHT% font ',10'
set output 'runs.png'
set termoption noenhanced
set style fill solid 0.6 border
set key off
set grid xtics
set yrange [%Y_MAX%:-0.6]
set xrange [0:*]
set offsets 0, graph 0.12, 0, 0
color(state) = state > 0 ? 0x8e44ad : 0xe67e22
set multiplot title %TITLE%
set tmargin at screen %TOP%
set bmargin at screen %BOTTOM%
set lmargin at screen %LEFT%
set rmargin at screen %MIDDLE_LEFT%
set ytics scale 0 font ',9'
set xlabel 'CPU time of the solve [s] (IPOPT and the callbacks)'
plot 'runs.dat' using (0):1%YTIC% with points ps 0, \
     '' using 3:1:(0):3:($1-0.35):($1+0.35):(color($5)) with boxxyerror lc rgb variable, \
     '' using 3:1:(sprintf(' %.3g', $3)) with labels left font ',8', \
     '' using (0):1:($5 < 0 ? ' no report' : '') with labels left font ',8' tc rgb '#c0392b'
set lmargin at screen %MIDDLE_RIGHT%
set rmargin at screen 0.97
unset ytics
set xtics %ITERATION_STEP%
set xlabel 'IPOPT iterations'
plot 'runs.dat' using 4:1:(0):4:($1-0.35):($1+0.35):(color($5)) with boxxyerror lc rgb variable, \
     '' using 4:1:(sprintf(' %.0f', $4)) with labels left font ',8'
unset multiplot
