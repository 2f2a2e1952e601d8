set terminal svg size 720,440 noenhanced font 'sans,12' background rgb 'white'
set output '/work/runs/reopen-stack/plots/gait.svg'
set title 'layer gait: gait_traversal learned by policy_gradient'
set xlabel 'iteration'
set ylabel 'mm/s'
set grid
set key outside bottom center horizontal
set offsets 0.5, 0.5, 0, 0
$s0 << EOD
1 164.50611812741545
2 180.5053137064031
3 187.06869250060197
4 194.516447858205
5 116.85909947811527
6 199.2211069184729
7 208.94684624330202
8 188.80152347709114
9 232.59574799287756
10 213.6310842062637
11 241.1781785977806
12 246.4322482215876
13 256.8039494279482
14 274.2890523791174
15 258.1108897345736
16 288.61780972061877
17 328.63772922740134
18 339.63285162760127
19 341.5275559747349
20 340.50867672046496
21 341.6906474547389
22 339.6670406197973
23 348.68255390534574
EOD
$s1 << EOD
24 363.82524941790257 360.66376215259646 366.9867366832087
EOD
plot $s0 using 1:2 with linespoints pointtype 7 pointsize 0.8 linewidth 1.5 title 'mean score of each iteration''s batch', \
     $s1 using 1:2:3:4 with yerrorbars pointtype 7 pointsize 0.8 linewidth 1.5 title 'learned policy, 30 fresh trials (95% bar)'
