set terminal svg size 720,440 noenhanced font 'sans,12' background rgb 'white'
set output '/work/measure/repro-seed3/plots/fig5.svg'
set title 'Fig. 5, gait A: ball-acquisition success of each iteration''s base policy'
set xlabel 'iteration'
set ylabel 'success rate'
set grid
set key outside bottom center horizontal
set offsets 0.5, 0.5, 0, 0
set yrange [0:1]
$s0 << EOD
0 0.06 0.027786123963188192 0.1247681544589592
1 0.09 0.04807254000256516 0.1622621285271631
2 0.05 0.02154367915436796 0.11175046923191913
3 0.07 0.03431926106727268 0.137495147390735
4 0.03 0.010254524024038925 0.0845193642905276
5 0.05 0.02154367915436796 0.11175046923191913
6 0.06 0.027786123963188192 0.1247681544589592
7 0.06 0.027786123963188192 0.1247681544589592
8 0.09 0.04807254000256516 0.1622621285271631
9 0.08 0.041093461484380624 0.14998107700948735
10 0.09 0.04807254000256516 0.1622621285271631
EOD
$s1 << EOD
0 0.044 0.025169233116515616 0.06283076688348438
10 0.078 0.05759737858025232 0.09840262141974768
EOD
$s2 << EOD
0 0.26
8 0.77
EOD
plot $s0 using 1:2:3:4 with yerrorlines pointtype 7 pointsize 0.8 linewidth 1.5 title 'base policy, 100 fresh trials each (Wilson 95%)', \
     $s1 using 1:2:3:4 with yerrorbars pointtype 7 pointsize 0.8 linewidth 1.5 title 'initial and best: mean of 5 x 100 trials (t 95%)', \
     $s2 using 1:2 with points pointtype 7 pointsize 0.8 linewidth 1.5 title 'paper (physical ERS-7): 26% -> 77% in 8 iterations'
