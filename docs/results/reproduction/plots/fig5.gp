set terminal svg size 720,440 noenhanced font 'sans,12' background rgb 'white'
set output '/work/measure/repro-full-e372828/plots/fig5.svg'
set title 'Fig. 5, gait A: ball-acquisition success of each iteration''s base policy'
set xlabel 'iteration'
set ylabel 'success rate'
set grid
set key outside bottom center horizontal
set offsets 0.5, 0.5, 0, 0
set yrange [0:1]
$s0 << EOD
0 0.05 0.02154367915436796 0.11175046923191913
1 0 3.469446951953614e-18 0.03699349820698568
2 0 3.469446951953614e-18 0.03699349820698568
3 0.04 0.01566330399154762 0.0983707143588792
4 0.03 0.010254524024038925 0.0845193642905276
5 0.03 0.010254524024038925 0.0845193642905276
6 0.03 0.010254524024038925 0.0845193642905276
7 0.05 0.02154367915436796 0.11175046923191913
8 0.06 0.027786123963188192 0.1247681544589592
9 0.07 0.03431926106727268 0.137495147390735
10 0.07 0.03431926106727268 0.137495147390735
EOD
$s1 << EOD
0 0.038 0.011081365976620985 0.06491863402337901
10 0.046 0.006150516076510876 0.08584948392348912
EOD
$s2 << EOD
0 0.26
8 0.77
EOD
plot $s0 using 1:2:3:4 with yerrorlines pointtype 7 pointsize 0.8 linewidth 1.5 title 'base policy, 100 fresh trials each (Wilson 95%)', \
     $s1 using 1:2:3:4 with yerrorbars pointtype 7 pointsize 0.8 linewidth 1.5 title 'initial and best: mean of 5 x 100 trials (t 95%)', \
     $s2 using 1:2 with points pointtype 7 pointsize 0.8 linewidth 1.5 title 'paper (physical ERS-7): 26% -> 77% in 8 iterations'
