set style fill solid 0.6
set boxwidth 0.7
set xtics rotate by 45 right font ',8'
set ylabel '%METRIC% ratio (mean ± SD)'
set yrange [0:*]
set xrange [-0.6:%X_MAX%]
set grid ytics
plot 'ratios.dat' using 1:3:xtic(2) with boxes notitle, '' using 1:3:4 with yerrorbars lc 'black' pt 0 notitle, 1 with lines lc 'black' dt 2 notitle
