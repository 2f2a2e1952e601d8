set terminal svg size 720,440 noenhanced font 'sans,12' background rgb 'white'
set output '/work/measure/jac/repro-sparse-seed2/plots/acquisition_A.svg'
set title 'layer acquisition_A: ball_acquisition learned by policy_gradient'
set xlabel 'iteration'
set ylabel 'success rate'
set grid
set key outside bottom center horizontal
set offsets 0.5, 0.5, 0, 0
set yrange [0:1]
$s0 << EOD
1 0.6666666666666666 0.39062208887279953 0.8618799089087867
2 0.75 0.4676946650664343 0.9110583316059452
3 0.25 0.08894166839405476 0.5323053349335656
4 0.8333333333333334 0.5519691377470267 0.9530348578161462
5 0.5833333333333334 0.31951131254954973 0.8067396863412435
6 0.8333333333333334 0.5519691377470267 0.9530348578161462
7 0.08333333333333333 0.014865094404917095 0.35387991114111694
8 0.5833333333333334 0.31951131254954973 0.8067396863412435
9 0.75 0.4676946650664343 0.9110583316059452
10 0.3333333333333333 0.13812009109121315 0.6093779111272004
EOD
$s1 << EOD
11 0.78 0.6892964648501421 0.8499871761539459
EOD
plot $s0 using 1:2:3:4 with yerrorlines pointtype 7 pointsize 0.8 linewidth 1.5 title 'score of each iteration''s base policy (Wilson 95% bars)', \
     $s1 using 1:2:3:4 with yerrorbars pointtype 7 pointsize 0.8 linewidth 1.5 title 'learned policy, 100 fresh trials (95% bar)'
