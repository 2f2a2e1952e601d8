set terminal svg size 720,440 noenhanced font 'sans,12' background rgb 'white'
set output '/work/measure/repro-seed3/plots/gait_A.svg'
set title 'layer gait_A: gait_traversal learned by policy_gradient'
set xlabel 'iteration'
set ylabel 'mm/s'
set grid
set key outside bottom center horizontal
set offsets 0.5, 0.5, 0, 0
$s0 << EOD
1 189.32651086787936
2 153.2511460478945
3 230.509455201482
4 177.14411650037854
5 213.71293440561857
6 221.07858943704656
7 237.6107305304283
8 232.3501276523187
9 252.52848793867557
10 295.0623123618618
11 316.6925893980106
12 317.74703176473037
13 326.0097204120406
14 294.87512224766226
15 326.9875265886084
16 357.0916116299047
17 357.2346018102764
18 359.3894143761455
19 359.432473784342
20 372.2625367413445
21 363.7805255073866
22 356.8281561489725
23 375.7310176425334
EOD
$s1 << EOD
24 389.33720924131325 376.3683121066273 402.3061063759992
EOD
plot $s0 using 1:2 with linespoints pointtype 7 pointsize 0.8 linewidth 1.5 title 'mean score of each iteration''s batch', \
     $s1 using 1:2:3:4 with yerrorbars pointtype 7 pointsize 0.8 linewidth 1.5 title 'learned policy, 30 fresh trials (95% bar)'
