set terminal svg size 720,440 noenhanced font 'sans,12' background rgb 'white'
set output '/work/repro/out/plots/acquisition_C.svg'
set title 'layer acquisition_C: ball_acquisition learned by policy_gradient'
set xlabel 'iteration'
set ylabel 'success rate'
set grid
set key outside bottom center horizontal
set offsets 0.5, 0.5, 0, 0
set yrange [0:1]
$s0 << EOD
1 0.16666666666666666 0.04696514218385378 0.4480308622529734
2 0.25 0.08894166839405476 0.5323053349335656
3 0 2.7755575615628914e-17 0.24249400665524085
4 0.16666666666666666 0.04696514218385378 0.4480308622529734
5 0 2.7755575615628914e-17 0.24249400665524085
6 0.08333333333333333 0.014865094404917095 0.35387991114111694
7 0.16666666666666666 0.04696514218385378 0.4480308622529734
8 0 2.7755575615628914e-17 0.24249400665524085
9 0 2.7755575615628914e-17 0.24249400665524085
10 0.3333333333333333 0.13812009109121315 0.6093779111272004
EOD
$s1 << EOD
11 0.16 0.10095288488804782 0.24420269389270244
EOD
plot $s0 using 1:2:3:4 with yerrorlines pointtype 7 pointsize 0.8 linewidth 1.5 title 'score of each iteration''s base policy (Wilson 95% bars)', \
     $s1 using 1:2:3:4 with yerrorbars pointtype 7 pointsize 0.8 linewidth 1.5 title 'learned policy, 100 fresh trials (95% bar)'
