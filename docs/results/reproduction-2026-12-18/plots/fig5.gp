set terminal svg size 720,440 noenhanced font 'sans,12' background rgb 'white'
set output '/work/repro/out/plots/fig5.svg'
set title 'Fig. 5, gait A: ball-acquisition success of each iteration''s base policy'
set xlabel 'iteration'
set ylabel 'success rate'
set grid
set key outside bottom center horizontal
set offsets 0.5, 0.5, 0, 0
set yrange [0:1]
$s0 << EOD
0 0 3.469446951953614e-18 0.03699349820698568
1 0.03 0.010254524024038925 0.0845193642905276
2 0.03 0.010254524024038925 0.0845193642905276
3 0.01 0.0017674320641406505 0.054486196178705315
4 0.01 0.0017674320641406505 0.054486196178705315
5 0.01 0.0017674320641406505 0.054486196178705315
6 0.01 0.0017674320641406505 0.054486196178705315
7 0.01 0.0017674320641406505 0.054486196178705315
8 0 3.469446951953614e-18 0.03699349820698568
9 0 3.469446951953614e-18 0.03699349820698568
10 0 3.469446951953614e-18 0.03699349820698568
EOD
$s1 << EOD
0 0.016 0 0.03483076688348438
10 0.004 0 0.010800873806582557
EOD
$s2 << EOD
0 0.26
8 0.77
EOD
plot $s0 using 1:2:3:4 with yerrorlines pointtype 7 pointsize 0.8 linewidth 1.5 title 'base policy, 100 fresh trials each (Wilson 95%)', \
     $s1 using 1:2:3:4 with yerrorbars pointtype 7 pointsize 0.8 linewidth 1.5 title 'initial and best: mean of 5 x 100 trials (t 95%)', \
     $s2 using 1:2 with points pointtype 7 pointsize 0.8 linewidth 1.5 title 'paper (physical ERS-7): 26% -> 77% in 8 iterations'
