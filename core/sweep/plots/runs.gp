set terminal pngcairo size 1200,800 font ',10'
set output 'runs.png'
set multiplot layout 2,1
set style fill solid 0.6
set boxwidth 0.7
set xtics rotate by 60 right font ',7'
set ylabel 'CPU time [s]'
plot 'runs.dat' using 1:3:xtic(2) with boxes notitle
set ylabel 'iterations'
plot 'runs.dat' using 1:4:xtic(2) with boxes notitle
unset multiplot
