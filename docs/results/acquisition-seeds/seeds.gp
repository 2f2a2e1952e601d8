# Five runs of configs/acquisition.yaml on configs/gait-learned.yaml, each learned policy on 500
# fresh trials (seed 1001), and the best run again on a second fresh seed (1002); numbers in
# docs/results/acquisition.md. Redraw: cd docs/results/acquisition-seeds && gnuplot seeds.gp
set terminal svg size 720,420 font "sans,12"
set output 'seeds.svg'
set title "Ball acquisition on configs/gait-learned.yaml: learned policies on 500 fresh trials each"
set ylabel "capture rate (%), Wilson 95% interval"
set yrange [0:80]
set xrange [-0.6:8.2]
set grid ytics
set xtics scale 0
set style fill solid 0.7 border -1
set boxwidth 0.6
set arrow from -0.6,48.8 to 5.5,48.8 nohead dt 2 lw 1.5 lc rgb "#b00000"
set arrow from 6.1,51.6 to 8.2,51.6 nohead dt 2 lw 1.5 lc rgb "#b00000"
set label "trials of seed 1001" at 2.5,75 center
set label "seed 1002" at 7.1,75 center
set label "dashed: the bar, twice the initial rate and 25 points more" at -0.4,68 tc rgb "#b00000"
set label "paper, gait A: 26% -> 77%" at -0.4,63 tc rgb "#404040"
plot 'seeds.dat' using 1:2:6:xtic(5) with boxes lc rgb variable notitle, \
     '' using 1:2:3:4 with yerrorbars lc rgb "black" pt 0 notitle
