set terminal svg size 720,440 noenhanced font 'sans,12' background rgb 'white'
set output '/work/measure/jac/repro-sparse/plots/gait_A.svg'
set title 'layer gait_A: gait_traversal learned by policy_gradient'
set xlabel 'iteration'
set ylabel 'mm/s'
set grid
set key outside bottom center horizontal
set offsets 0.5, 0.5, 0, 0
$s0 << EOD
1 216.25529010872455
2 195.57019524822178
3 204.21251095899729
4 205.36095738609214
5 215.8503583868517
6 223.97470863906491
7 240.9469032726682
8 250.75313598218398
9 263.8777882343549
10 282.52675347290835
11 296.9896573346759
12 318.4907249136033
13 348.489827636522
14 320.9287988340001
15 352.9308355381015
16 340.37962364611633
17 333.18927275426967
18 344.28076598702285
19 350.43330455612926
20 352.9936830228348
21 374.21238185134547
22 364.3170059410025
23 356.4476590134264
EOD
$s1 << EOD
24 400.66758914737505 396.53874058741843 404.7964377073317
EOD
plot $s0 using 1:2 with linespoints pointtype 7 pointsize 0.8 linewidth 1.5 title 'mean score of each iteration''s batch', \
     $s1 using 1:2:3:4 with yerrorbars pointtype 7 pointsize 0.8 linewidth 1.5 title 'learned policy, 30 fresh trials (95% bar)'
