# SPDX-License-Identifier: GPL-3.0-or-later
# figures/freqs.gp -- the forcing frequencies omega_4..omega_9 of (30) of each
# case against its free frequencies omega_p, omega_v (41)-(42): a forcing
# frequency near omega_v is a resonance of (44)-(45).
# Called as: gnuplot -e "data='...tsv'; out='...tex'" figures/freqs.gp
# data: scripts/case_pictures.py freqs (case i omega_i omega_p omega_v)
set terminal cairolatex pdf size 15cm,7.5cm
set output out
set logscale y
set yrange [1:200]
set xrange [0.4:8.8]
set xtics 1
set xlabel 'case'
set ylabel '$\omega$ (rad per rad of orbit)'
set grid ytics lc rgb '#dddddd'
set key outside right top samplen 2 spacing 1.2 width 3
sel(i, a, b) = (i == a || i == b) ? 1 : 0
plot data using 1:4 with points pt 5 ps 1.6 lc rgb '#000000' title '$\omega_p$', \
     data using 1:5 with points pt 4 ps 2.4 lw 2 lc rgb '#000000' title '$\omega_v$', \
     data using ($1-0.2):(sel($2,4,6) ? $3 : NaN) with points pt 2 ps 1.0 lw 1.5 lc rgb '#c0392b' title '$\omega_4=\omega_6$', \
     data using ($1-0.2):(sel($2,7,7) ? $3 : NaN) with points pt 3 ps 1.0 lw 1.5 lc rgb '#c0392b' title '$\omega_7$', \
     data using ($1+0.14):(sel($2,5,5) ? $3 : NaN) with points pt 6 ps 0.9 lw 1.5 lc rgb '#1f5fa8' title '$\omega_5$', \
     data using ($1+0.28):(sel($2,8,8) ? $3 : NaN) with points pt 8 ps 0.9 lw 1.5 lc rgb '#1f5fa8' title '$\omega_8$', \
     data using ($1+0.42):(sel($2,9,9) ? $3 : NaN) with points pt 10 ps 0.9 lw 1.5 lc rgb '#1f5fa8' title '$\omega_9$'
