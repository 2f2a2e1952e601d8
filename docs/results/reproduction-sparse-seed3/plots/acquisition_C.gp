set terminal svg size 720,440 noenhanced font 'sans,12' background rgb 'white'
set output '/work/measure/repro-seed3/plots/acquisition_C.svg'
set title 'layer acquisition_C: ball_acquisition learned by policy_gradient'
set xlabel 'iteration'
set ylabel 'success rate'
set grid
set key outside bottom center horizontal
set offsets 0.5, 0.5, 0, 0
set yrange [0:1]
$s0 << EOD
1 0 2.7755575615628914e-17 0.24249400665524085
2 0 2.7755575615628914e-17 0.24249400665524085
3 0 2.7755575615628914e-17 0.24249400665524085
4 0 2.7755575615628914e-17 0.24249400665524085
5 0 2.7755575615628914e-17 0.24249400665524085
6 0 2.7755575615628914e-17 0.24249400665524085
7 0 2.7755575615628914e-17 0.24249400665524085
8 0 2.7755575615628914e-17 0.24249400665524085
9 0 2.7755575615628914e-17 0.24249400665524085
10 0 2.7755575615628914e-17 0.24249400665524085
EOD
$s1 << EOD
11 0 3.469446951953614e-18 0.03699349820698568
EOD
plot $s0 using 1:2:3:4 with yerrorlines pointtype 7 pointsize 0.8 linewidth 1.5 title 'score of each iteration''s base policy (Wilson 95% bars)', \
     $s1 using 1:2:3:4 with yerrorbars pointtype 7 pointsize 0.8 linewidth 1.5 title 'learned policy, 100 fresh trials (95% bar)'
