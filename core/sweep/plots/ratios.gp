# The first compared metric's ratio to the reference per group and compared value: bars from 0
# with ± SD, the dashed line at 1 (as fast as the reference). Labels printed as written.
reset
set termoption noenhanced
set style fill solid 0.6 border
set boxwidth 0.7
set key off
set xtics %XTICS_ROTATION% font ',9'
set title %TITLE%
set ylabel %Y_LABEL%
set yrange [0:*]
set offsets 0, 0, graph 0.08, 0
set xrange [-0.6:%X_MAX%]
set grid ytics
plot 'ratios.dat' using 1:3:xtic(2) with boxes lc rgb '#8e44ad', '' using 1:3:4 with yerrorbars lc 'black' pt 7 ps 0.4, 1 with lines lc 'black' dt 2
