set terminal pngcairo size 900,560
set output 'flows-k1.png'
set logscale x 2
set xlabel 'flows N'
set ylabel 'K1 (nats per loss event)'
set key top left
set grid
err(sd, se) = sd == sd ? sd : se
plot log(x) with lines dt 2 lc rgb '#888888' title 'ln N (uniformly random loser)', \
     'flows-k1.dat' using 1:2:(err($3, $4)) with yerrorlines pt 7 lc rgb '#1f77b4' title 'packet level', \
     'flows-k1.dat' using 1:5:(err($6, $7)) with yerrorlines pt 5 lc rgb '#d62728' title 'fluid+phase model'
