set terminal svg size 720,440 noenhanced font 'sans,12' background rgb 'white'
set output '/work/repro/out/plots/gait_A.svg'
set title 'layer gait_A: gait_traversal learned by policy_gradient'
set xlabel 'iteration'
set ylabel 'mm/s'
set grid
set key outside bottom center horizontal
set offsets 0.5, 0.5, 0, 0
$s0 << EOD
1 216.4435015567308
2 199.61888109355098
3 199.20856107921801
4 214.02302847908192
5 217.23725482257566
6 249.72674613784955
7 258.40367800738926
8 280.0504169455105
9 260.078280324024
10 307.40570920006274
11 302.5974427360553
12 297.2186935552157
13 323.64902724919546
14 336.7779375327734
15 257.89826444935596
16 342.4190130674409
17 330.35239265534904
18 305.42782832602046
19 336.05630994466384
20 347.7597046113076
21 353.07762361741993
22 369.8147504028015
23 381.0615004203693
EOD
$s1 << EOD
24 333.33164814024934 326.3934557078483 340.26984057265037
EOD
plot $s0 using 1:2 with linespoints pointtype 7 pointsize 0.8 linewidth 1.5 title 'mean score of each iteration''s batch', \
     $s1 using 1:2:3:4 with yerrorbars pointtype 7 pointsize 0.8 linewidth 1.5 title 'learned policy, 30 fresh trials (95% bar)'
