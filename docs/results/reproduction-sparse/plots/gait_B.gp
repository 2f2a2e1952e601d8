set terminal svg size 720,440 noenhanced font 'sans,12' background rgb 'white'
set output '/work/measure/jac/repro-sparse/plots/gait_B.svg'
set title 'layer gait_B: gait_traversal learned by policy_gradient'
set xlabel 'iteration'
set ylabel 'mm/s'
set grid
set key outside bottom center horizontal
set offsets 0.5, 0.5, 0, 0
$s0 << EOD
1 163.0828206453774
2 203.8611850535172
3 205.32559845278598
4 211.4919698857561
5 227.5416785976681
6 208.77639032222532
7 225.7751231314028
8 239.68031878850246
9 251.1808417617402
10 233.14437693871133
11 279.2335385407566
12 304.0547059710153
13 215.74039662772077
14 267.84668722825256
15 318.390906505414
16 345.91668031429367
17 357.32259397568754
18 380.48977116328444
19 391.3705664974674
20 408.93245468300614
21 318.1613956709314
22 396.5576209412687
23 383.9692338094539
EOD
$s1 << EOD
24 411.4439128775224 406.9078255541213 415.9800002009235
EOD
plot $s0 using 1:2 with linespoints pointtype 7 pointsize 0.8 linewidth 1.5 title 'mean score of each iteration''s batch', \
     $s1 using 1:2:3:4 with yerrorbars pointtype 7 pointsize 0.8 linewidth 1.5 title 'learned policy, 30 fresh trials (95% bar)'
