set terminal svg size 720,440 noenhanced font 'sans,12' background rgb 'white'
set output '/work/measure/repro-seed3/plots/gait_C.svg'
set title 'layer gait_C: gait_traversal learned by policy_gradient'
set xlabel 'iteration'
set ylabel 'mm/s'
set grid
set key outside bottom center horizontal
set offsets 0.5, 0.5, 0, 0
$s0 << EOD
1 157.2789043912539
2 218.46003792614727
3 235.68822074000533
4 235.1220963051525
5 270.0670608911806
6 274.8646321656659
7 238.9439944842171
8 267.4783562692468
9 296.53112605218496
10 307.8461767089414
11 316.32787223527447
12 298.3240022633949
13 313.96499851853764
14 342.50456832080374
15 348.8948497641304
16 359.61908897794814
17 344.3031062384026
18 354.678895611899
19 366.6257900309867
20 366.28211550158
21 358.1644117961959
22 386.69928643643
23 394.52010507935705
EOD
$s1 << EOD
24 412.5940896638175 409.4399890195681 415.7481903080669
EOD
plot $s0 using 1:2 with linespoints pointtype 7 pointsize 0.8 linewidth 1.5 title 'mean score of each iteration''s batch', \
     $s1 using 1:2:3:4 with yerrorbars pointtype 7 pointsize 0.8 linewidth 1.5 title 'learned policy, 30 fresh trials (95% bar)'
