set terminal svg size 720,440 noenhanced font 'sans,12' background rgb 'white'
set output '/work/measure/repro-seed3/plots/acquisition_A.svg'
set title 'layer acquisition_A: ball_acquisition learned by policy_gradient'
set xlabel 'iteration'
set ylabel 'success rate'
set grid
set key outside bottom center horizontal
set offsets 0.5, 0.5, 0, 0
set yrange [0:1]
$s0 << EOD
1 0 2.7755575615628914e-17 0.24249400665524085
2 0 2.7755575615628914e-17 0.24249400665524085
3 0.08333333333333333 0.014865094404917095 0.35387991114111694
4 0.16666666666666666 0.04696514218385378 0.4480308622529734
5 0 2.7755575615628914e-17 0.24249400665524085
6 0.08333333333333333 0.014865094404917095 0.35387991114111694
7 0.08333333333333333 0.014865094404917095 0.35387991114111694
8 0.08333333333333333 0.014865094404917095 0.35387991114111694
9 0.08333333333333333 0.014865094404917095 0.35387991114111694
10 0 2.7755575615628914e-17 0.24249400665524085
EOD
$s1 << EOD
11 0.07 0.03431926106727268 0.137495147390735
EOD
plot $s0 using 1:2:3:4 with yerrorlines pointtype 7 pointsize 0.8 linewidth 1.5 title 'score of each iteration''s base policy (Wilson 95% bars)', \
     $s1 using 1:2:3:4 with yerrorbars pointtype 7 pointsize 0.8 linewidth 1.5 title 'learned policy, 100 fresh trials (95% bar)'
