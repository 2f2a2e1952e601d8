set terminal svg size 720,440 noenhanced font 'sans,12' background rgb 'white'
set output '/work/repro/out/plots/gait_B.svg'
set title 'layer gait_B: gait_traversal learned by policy_gradient'
set xlabel 'iteration'
set ylabel 'mm/s'
set grid
set key outside bottom center horizontal
set offsets 0.5, 0.5, 0, 0
$s0 << EOD
1 163.02172482826563
2 203.61808256253423
3 201.8968105209351
4 210.66908980474656
5 214.17079907635545
6 231.18213722453544
7 244.88753674522707
8 247.17237814250697
9 258.97015639861
10 286.18582001312024
11 320.24236002277917
12 321.0198885240505
13 335.77135228458525
14 348.77864489395085
15 367.33808063807027
16 385.8060120072736
17 406.9653278353715
18 382.46039643870733
19 389.2443592023336
20 371.21023164141303
21 401.3809382489311
22 406.7618803635177
23 392.29579194727404
EOD
$s1 << EOD
24 462.1621398693814 457.9484211434247 466.3758585953381
EOD
plot $s0 using 1:2 with linespoints pointtype 7 pointsize 0.8 linewidth 1.5 title 'mean score of each iteration''s batch', \
     $s1 using 1:2:3:4 with yerrorbars pointtype 7 pointsize 0.8 linewidth 1.5 title 'learned policy, 30 fresh trials (95% bar)'
