set terminal svg size 720,440 noenhanced font 'sans,12' background rgb 'white'
set output '/work/measure/jac/repro-sparse/plots/fig5.svg'
set title 'Fig. 5, gait A: ball-acquisition success of each iteration''s base policy'
set xlabel 'iteration'
set ylabel 'success rate'
set grid
set key outside bottom center horizontal
set offsets 0.5, 0.5, 0, 0
set yrange [0:1]
$s0 << EOD
0 0.22 0.15001282384605402 0.31070353514985793
1 0.33 0.24563122734128034 0.4269465620490947
2 0.38 0.29097599252478734 0.47790244704488916
3 0.59 0.4920143005341078 0.6813268697886348
4 0.75 0.656955364519384 0.8245478863771232
5 0.84 0.7557973061072976 0.8990471151119521
6 0.92 0.8500189229905127 0.9589065385156194
7 0.67 0.5730534379509052 0.7543687726587197
8 0.77 0.6784561697712622 0.8415673411969654
9 0.79 0.7002003116591013 0.858343459380847
10 0.91 0.837737871472837 0.9519274599974348
EOD
$s1 << EOD
0 0.244 0.18406478748903626 0.3039352125109637
10 0.892 0.866553460285083 0.9174465397149171
EOD
$s2 << EOD
0 0.26
8 0.77
EOD
plot $s0 using 1:2:3:4 with yerrorlines pointtype 7 pointsize 0.8 linewidth 1.5 title 'base policy, 100 fresh trials each (Wilson 95%)', \
     $s1 using 1:2:3:4 with yerrorbars pointtype 7 pointsize 0.8 linewidth 1.5 title 'initial and best: mean of 5 x 100 trials (t 95%)', \
     $s2 using 1:2 with points pointtype 7 pointsize 0.8 linewidth 1.5 title 'paper (physical ERS-7): 26% -> 77% in 8 iterations'
