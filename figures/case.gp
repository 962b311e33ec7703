# figures/case.gp -- the paper's Figs. 3-10 for one case: pitch psi and
# vibration u over 1/12 orbit; closed form (51)/(52) as lines, numerical
# integration of (12)-(15) as dots (thinned), the end of the slew marked.
# Called as: gnuplot -e "data='...'; out='...tex'; dt=DEG" figures/case.gp
# data: `slewvop compare --format tsv` (theta psi_num psi_ana psi_lin u_num u_ana u_lin)
set terminal cairolatex pdf size 15cm,10cm
set output out
set multiplot layout 2,1 margins 0.12,0.98,0.11,0.91 spacing 0,0.05
set xrange [0:30]
set grid lc rgb '#dddddd'
set key at screen 0.55,0.995 center top horizontal samplen 2 width 1
set arrow 1 from dt, graph 0 to dt, graph 1 nohead dt 2 lc rgb '#888888'
set label 1 'end of slew' at dt, graph 0.93 offset 0.5,0 left
set ylabel '$\psi$ (rad)'
set format x ''
plot data using ($1*180/pi):3 with lines lw 2 lc rgb '#1f5fa8' title 'closed form (51)/(52)', \
     data every 25 using ($1*180/pi):2 with points pt 7 ps 0.35 lc rgb '#c0392b' title 'numerical (12)-(15)'
set ylabel '$u$ (tip deflection$/l$)'
set xlabel '$\theta$ (deg)'
set format x '%g'
unset label 1
plot data using ($1*180/pi):6 with lines lw 2 lc rgb '#1f5fa8' notitle, \
     data every 25 using ($1*180/pi):5 with points pt 7 ps 0.35 lc rgb '#c0392b' notitle
unset multiplot
