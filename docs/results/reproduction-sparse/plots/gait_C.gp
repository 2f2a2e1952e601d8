set terminal svg size 720,440 noenhanced font 'sans,12' background rgb 'white'
set output '/work/measure/jac/repro-sparse/plots/gait_C.svg'
set title 'layer gait_C: gait_traversal learned by policy_gradient'
set xlabel 'iteration'
set ylabel 'mm/s'
set grid
set key outside bottom center horizontal
set offsets 0.5, 0.5, 0, 0
$s0 << EOD
1 189.9888978182174
2 171.83718477069604
3 211.5745547038754
4 205.50343921725727
5 231.0324195565916
6 231.3256143362108
7 230.80672193480302
8 255.4945597325129
9 283.50103728520116
10 275.6818686449968
11 262.9901235162993
12 262.07556460204785
13 294.22361553298646
14 304.09899935012487
15 320.1730780345273
16 337.5579404105486
17 347.3054432404984
18 355.43899831338126
19 355.3653123374273
20 350.6379259307832
21 364.9768721039828
22 362.389757104634
23 389.2514037253039
EOD
$s1 << EOD
24 412.3823960030173 394.19327679594795 430.5715152100866
EOD
plot $s0 using 1:2 with linespoints pointtype 7 pointsize 0.8 linewidth 1.5 title 'mean score of each iteration''s batch', \
     $s1 using 1:2:3:4 with yerrorbars pointtype 7 pointsize 0.8 linewidth 1.5 title 'learned policy, 30 fresh trials (95% bar)'
