# figures/validity.gp -- validity maps: the relative pitch error of the closed
# form (max |psi error| over half the peak-to-peak of psi, 1/12 orbit) over
# (Delta theta, r_v) and (Delta theta, length ratio) around Case 1, from
# `slewvop sweep`; the eight paper cases marked.
# Called as: gnuplot -e "rv='...tsv'; el='...tsv'; marks='...tsv'; out='...tex'" figures/validity.gp
set terminal cairolatex pdf size 16cm,8cm
set output out
set multiplot layout 1,2
set logscale cb
set cbrange [1e-3:1]
set format cb '$10^{%T}$'
set palette defined (0 '#2c7bb6', 1 '#abd9e9', 2 '#ffffbf', 3 '#fdae61', 4 '#d7191c')
set xlabel '$\Delta\theta$ (deg)'
set tics out
set key off
set ylabel '$r_v$ (cycles/orbit)'
set title 'relative pitch error, $\epsilon_l = 3$'
plot rv using 1:2:4 with image, \
     marks using 2:3 with points pt 7 ps 0.8 lc rgb 'black', \
     marks using 2:3:(sprintf('%d', $1)) with labels offset 0.9,0.6 tc rgb 'black'
set ylabel '$\epsilon_l$'
set title 'relative pitch error, $r_v = 60$'
plot el using 1:2:4 with image, \
     marks using 2:4 with points pt 7 ps 0.8 lc rgb 'black', \
     marks using 2:4:(sprintf('%d', $1)) with labels offset 0.9,0.6 tc rgb 'black'
unset multiplot
