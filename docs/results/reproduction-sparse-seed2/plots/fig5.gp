set terminal svg size 720,440 noenhanced font 'sans,12' background rgb 'white'
set output '/work/measure/jac/repro-sparse-seed2/plots/fig5.svg'
set title 'Fig. 5, gait A: ball-acquisition success of each iteration''s base policy'
set xlabel 'iteration'
set ylabel 'success rate'
set grid
set key outside bottom center horizontal
set offsets 0.5, 0.5, 0, 0
set yrange [0:1]
$s0 << EOD
0 0.63 0.5322052958094291 0.7181763946567546
1 0.6 0.5020025867910618 0.6905987135675411
2 0.6 0.5020025867910618 0.6905987135675411
3 0.74 0.6462901055081282 0.8159530153525186
4 0.74 0.6462901055081282 0.8159530153525186
5 0.46 0.36560808309024106 0.5573513967663177
6 0.56 0.4622810465167699 0.6532797336983921
7 0.65 0.5525444329688796 0.7363575175690247
8 0.48 0.384645517580519 0.5768342223477603
9 0.68 0.5833738138954762 0.7633085267500092
10 0.7 0.6041514536665332 0.7810511470506724
EOD
$s1 << EOD
0 0.5980000000000001 0.5183010321530218 0.6776989678469784
10 0.77 0.7014268643889764 0.8385731356110236
EOD
$s2 << EOD
0 0.26
8 0.77
EOD
plot $s0 using 1:2:3:4 with yerrorlines pointtype 7 pointsize 0.8 linewidth 1.5 title 'base policy, 100 fresh trials each (Wilson 95%)', \
     $s1 using 1:2:3:4 with yerrorbars pointtype 7 pointsize 0.8 linewidth 1.5 title 'initial and best: mean of 5 x 100 trials (t 95%)', \
     $s2 using 1:2 with points pointtype 7 pointsize 0.8 linewidth 1.5 title 'paper (physical ERS-7): 26% -> 77% in 8 iterations'
