set terminal svg size 720,440 noenhanced font 'sans,12' background rgb 'white'
set output '/work/repro/out/plots/gait_C.svg'
set title 'layer gait_C: gait_traversal learned by policy_gradient'
set xlabel 'iteration'
set ylabel 'mm/s'
set grid
set key outside bottom center horizontal
set offsets 0.5, 0.5, 0, 0
$s0 << EOD
1 188.72100309675682
2 179.00063135240558
3 207.46209216988092
4 185.39283081405247
5 238.05867046458977
6 215.0727866617903
7 238.99993097258837
8 212.7549039874719
9 252.17636792631095
10 269.82603344312275
11 289.4887861741656
12 309.1554705924511
13 317.21838274678373
14 307.79036982374896
15 333.7213347216351
16 325.14072931544104
17 351.7751226872882
18 363.8698331277502
19 378.01084144465733
20 385.7408629692475
21 408.7202652776084
22 415.0029901650909
23 429.766184389997
EOD
$s1 << EOD
24 428.19399470398497 415.98252344888914 440.4054659590808
EOD
plot $s0 using 1:2 with linespoints pointtype 7 pointsize 0.8 linewidth 1.5 title 'mean score of each iteration''s batch', \
     $s1 using 1:2:3:4 with yerrorbars pointtype 7 pointsize 0.8 linewidth 1.5 title 'learned policy, 30 fresh trials (95% bar)'
