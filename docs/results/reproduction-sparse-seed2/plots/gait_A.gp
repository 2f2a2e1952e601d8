set terminal svg size 720,440 noenhanced font 'sans,12' background rgb 'white'
set output '/work/measure/jac/repro-sparse-seed2/plots/gait_A.svg'
set title 'layer gait_A: gait_traversal learned by policy_gradient'
set xlabel 'iteration'
set ylabel 'mm/s'
set grid
set key outside bottom center horizontal
set offsets 0.5, 0.5, 0, 0
$s0 << EOD
1 166.4553297947976
2 204.66555032293
3 136.11759164764194
4 172.92699187220958
5 183.36716593460523
6 179.83017582160892
7 224.1082767217416
8 138.3704993829885
9 230.8254680023944
10 186.43518507094598
11 184.68676653989556
12 230.80756680580288
13 242.3417801251823
14 260.46793775826694
15 280.6778477598442
16 272.02811782313614
17 261.1521574368707
18 277.7863780716915
19 254.02034497466673
20 272.7613635048655
21 279.8334995223512
22 269.22356292161993
23 315.6724391024736
EOD
$s1 << EOD
24 320.2909919382704 306.30789364579147 334.2740902307493
EOD
plot $s0 using 1:2 with linespoints pointtype 7 pointsize 0.8 linewidth 1.5 title 'mean score of each iteration''s batch', \
     $s1 using 1:2:3:4 with yerrorbars pointtype 7 pointsize 0.8 linewidth 1.5 title 'learned policy, 30 fresh trials (95% bar)'
