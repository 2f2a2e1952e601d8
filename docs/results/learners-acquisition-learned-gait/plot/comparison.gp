# Made by `laylearn compare`; re-plot with: cd 'runs/compare-acquisition-b12/plot' && gnuplot comparison.gp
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
     'cmaes.dat' using 1:3:4 with filledcurves lc rgb '#D55E00' notitle, \
     'cmaes.dat' using 1:2 with lines lw 2 lc rgb '#D55E00' title 'cmaes', \
     'bayes_opt.dat' using 1:3:4 with filledcurves lc rgb '#009E73' notitle, \
     'bayes_opt.dat' using 1:2 with lines lw 2 lc rgb '#009E73' title 'bayes_opt', \
     'hill_climb.dat' using 1:3:4 with filledcurves lc rgb '#CC79A7' notitle, \
     'hill_climb.dat' using 1:2 with lines lw 2 lc rgb '#CC79A7' title 'hill_climb', \
     'nelder_mead.dat' using 1:3:4 with filledcurves lc rgb '#E69F00' notitle, \
     'nelder_mead.dat' using 1:2 with lines lw 2 lc rgb '#E69F00' title 'nelder_mead', \
     'genetic.dat' using 1:3:4 with filledcurves lc rgb '#56B4E9' notitle, \
     'genetic.dat' using 1:2 with lines lw 2 lc rgb '#56B4E9' title 'genetic', \
     'random_search.dat' using 1:3:4 with filledcurves lc rgb '#000000' notitle, \
     'random_search.dat' using 1:2 with lines lw 2 lc rgb '#000000' title 'random_search', \
     0.362 with lines dt 2 lw 1 lc rgb 'gray40' title 'policy_gradient''s final level'
