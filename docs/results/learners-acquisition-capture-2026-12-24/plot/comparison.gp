# Made by `laylearn compare`; re-plot in this folder with: gnuplot comparison.gp
set terminal svg size 960,600 font 'sans,13' background rgb 'white'
set output 'comparison.svg'
set title 'acquisition: score of the recommended policy (mean over seeds, 95% band)' noenhanced
set xlabel 'learning trials'
set ylabel 'success rate on 24 fresh trials' noenhanced
set key below noenhanced
set grid
set xrange [0:798.72]
set style fill transparent solid 0.15 noborder
plot 'policy_gradient.dat' using 1:3:4 with filledcurves lc rgb '#0072B2' notitle, \
     'policy_gradient.dat' using 1:2 with lines lw 2 lc rgb '#0072B2' title 'policy_gradient', \
     'random_search.dat' using 1:3:4 with filledcurves lc rgb '#D55E00' notitle, \
     'random_search.dat' using 1:2 with lines lw 2 lc rgb '#D55E00' title 'random_search', \
     0.8540000000000001 with lines dt 2 lw 1 lc rgb 'gray40' title 'policy_gradient''s final level'
