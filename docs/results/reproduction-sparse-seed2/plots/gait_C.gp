set terminal svg size 720,440 noenhanced font 'sans,12' background rgb 'white'
set output '/work/measure/jac/repro-sparse-seed2/plots/gait_C.svg'
set title 'layer gait_C: gait_traversal learned by policy_gradient'
set xlabel 'iteration'
set ylabel 'mm/s'
set grid
set key outside bottom center horizontal
set offsets 0.5, 0.5, 0, 0
$s0 << EOD
1 186.8252611657022
2 180.58971436165086
3 203.92816077166634
4 140.4829455245612
5 204.3264666033439
6 238.4531631435589
7 256.87472042009193
8 263.5609871994774
9 239.5168936374723
10 253.40878483684608
11 248.94734769971305
12 302.164790241571
13 324.759373337968
14 359.4248371513966
15 366.4481462205506
16 359.26900007576745
17 393.0158289264139
18 369.9018841224603
19 395.4247532052386
20 422.5450032602532
21 403.10231385001066
22 424.66236913330346
23 419.3599211304466
EOD
$s1 << EOD
24 438.6074928213958 427.5732835251288 449.6417021176628
EOD
plot $s0 using 1:2 with linespoints pointtype 7 pointsize 0.8 linewidth 1.5 title 'mean score of each iteration''s batch', \
     $s1 using 1:2:3:4 with yerrorbars pointtype 7 pointsize 0.8 linewidth 1.5 title 'learned policy, 30 fresh trials (95% bar)'
