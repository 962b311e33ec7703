# SPDX-License-Identifier: GPL-3.0-or-later
# figures/scan.gp -- printed numbers of Cases 1-4 that match, against the
# beta1 the chain is run with (`slewvop check --scan beta1=0.78:0.80:201`,
# summed by scripts/scan_total.py), beta1 everywhere and in the mass matrix
# (22) only; the printed 0.7830 and the window of the most matches marked.
# Called as: gnuplot -e "all='...tsv'; mass='...tsv'; lo=...; hi=...; out='...tex'" figures/scan.gp
set terminal cairolatex pdf size 12cm,7cm
set output out
set xlabel '$\beta_1$ used by the chain'
set ylabel 'printed numbers that match (of 266)'
set xrange [0.78:0.80]
set xtics 0.005
set format x '%.3f'
set grid lc rgb '#dddddd'
set key at graph 0.03, graph 0.62 left Left reverse samplen 2
set yrange [184:211]
set object 1 rect from lo, graph 0 to hi, graph 1 fc rgb '#fdd49e' fs solid 0.6 noborder behind
set arrow 1 from 0.783, graph 0 to 0.783, graph 1 nohead dt 2 lc rgb '#555555'
set label 1 'printed $0.7830$' at 0.7833, graph 0.93 left
set label 2 'window' at hi, graph 0.95 left offset 0.3,0
plot all using 1:2 with histeps lw 2 lc rgb '#2c7bb6' title '$\beta_1$ everywhere', \
     mass using 1:2 with histeps lw 1.5 dt 3 lc rgb '#d7191c' title '$\beta_1$ in (22) only'
