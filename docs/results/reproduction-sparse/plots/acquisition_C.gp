set terminal svg size 720,440 noenhanced font 'sans,12' background rgb 'white'
set output '/work/measure/jac/repro-sparse/plots/acquisition_C.svg'
set title 'layer acquisition_C: ball_acquisition learned by policy_gradient'
set xlabel 'iteration'
set ylabel 'success rate'
set grid
set key outside bottom center horizontal
set offsets 0.5, 0.5, 0, 0
set yrange [0:1]
$s0 << EOD
1 0.3333333333333333 0.13812009109121315 0.6093779111272004
2 1 0.7575059933447592 1
3 0.5833333333333334 0.31951131254954973 0.8067396863412435
4 0.5 0.2537815976337061 0.7462184023662939
5 0.5833333333333334 0.31951131254954973 0.8067396863412435
6 0.5 0.2537815976337061 0.7462184023662939
7 0.5 0.2537815976337061 0.7462184023662939
8 0.6666666666666666 0.39062208887279953 0.8618799089087867
9 0.75 0.4676946650664343 0.9110583316059452
10 0.75 0.4676946650664343 0.9110583316059452
EOD
$s1 << EOD
11 0.84 0.7557973061072976 0.8990471151119521
EOD
plot $s0 using 1:2:3:4 with yerrorlines pointtype 7 pointsize 0.8 linewidth 1.5 title 'score of each iteration''s base policy (Wilson 95% bars)', \
     $s1 using 1:2:3:4 with yerrorbars pointtype 7 pointsize 0.8 linewidth 1.5 title 'learned policy, 100 fresh trials (95% bar)'
