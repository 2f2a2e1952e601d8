set terminal svg size 720,440 noenhanced font 'sans,12' background rgb 'white'
set output '/work/measure/repro-seed3/plots/gait_B.svg'
set title 'layer gait_B: gait_traversal learned by policy_gradient'
set xlabel 'iteration'
set ylabel 'mm/s'
set grid
set key outside bottom center horizontal
set offsets 0.5, 0.5, 0, 0
$s0 << EOD
1 194.89806458549143
2 146.40026521339843
3 202.48574841621274
4 192.33997058904396
5 221.60789473028046
6 169.177207315279
7 200.89767158594677
8 212.60395103100805
9 212.26470425709982
10 221.7751848389839
11 261.3972902464495
12 275.41020172343633
13 280.0547034898387
14 320.42908184109467
15 336.6302036879885
16 349.27768150446326
17 284.4489163103027
18 304.7798215883295
19 327.7766634791543
20 368.0454334569356
21 362.2160244930763
22 354.2933881734692
23 370.7596398974698
EOD
$s1 << EOD
24 430.3016801414876 426.0774706207063 434.5258896622689
EOD
plot $s0 using 1:2 with linespoints pointtype 7 pointsize 0.8 linewidth 1.5 title 'mean score of each iteration''s batch', \
     $s1 using 1:2:3:4 with yerrorbars pointtype 7 pointsize 0.8 linewidth 1.5 title 'learned policy, 30 fresh trials (95% bar)'
