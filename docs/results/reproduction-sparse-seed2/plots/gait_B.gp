set terminal svg size 720,440 noenhanced font 'sans,12' background rgb 'white'
set output '/work/measure/jac/repro-sparse-seed2/plots/gait_B.svg'
set title 'layer gait_B: gait_traversal learned by policy_gradient'
set xlabel 'iteration'
set ylabel 'mm/s'
set grid
set key outside bottom center horizontal
set offsets 0.5, 0.5, 0, 0
$s0 << EOD
1 175.6628277151652
2 202.67156909862103
3 176.4022546807423
4 217.04432480378213
5 199.22114433984706
6 226.6174537470101
7 225.544386804902
8 220.46731925386055
9 166.01045402817545
10 236.51971311027245
11 282.57785895146037
12 298.46735306512517
13 341.64062432689985
14 348.57618497090823
15 367.2073024283228
16 356.324221423755
17 352.2320338919169
18 340.57470349614897
19 328.1882670188714
20 350.71188989434063
21 361.0898294428009
22 376.6686709502577
23 366.0528599533349
EOD
$s1 << EOD
24 372.9113834432954 369.5105242115207 376.3122426750701
EOD
plot $s0 using 1:2 with linespoints pointtype 7 pointsize 0.8 linewidth 1.5 title 'mean score of each iteration''s batch', \
     $s1 using 1:2:3:4 with yerrorbars pointtype 7 pointsize 0.8 linewidth 1.5 title 'learned policy, 30 fresh trials (95% bar)'
