# SPDX-License-Identifier: GPL-3.0-or-later
# figures/osculating.gp -- the picture of averaging: the osculating amplitude
# A(theta) and phase gamma(theta) of the numerical solution (read in Butenin's
# velocity form at every point) against the lines the method draws, for the
# warm-up (top: the (51)-form's straight lines and first-order averaging's
# curves) and Case 1's vibration mode during the slew (bottom: (51)'s lines).
# Called as: gnuplot -e "wu='...tsv'; c1='...tsv'; out='...tex'" figures/osculating.gp
# wu: scripts/case_pictures.py osc_warmup (theta A_num A_method A_averaged gamma_num gamma_method gamma_averaged)
# c1: scripts/case_pictures.py osc_case (theta_deg Ap_num Ap_51 gp_num gp_51 Av_num Av_51 gv_num gv_51)
set terminal cairolatex pdf size 15cm,10cm
set output out
set multiplot layout 2,2
set grid lc rgb '#dddddd'
set format y '$%g$'
set key bottom left samplen 2.5 spacing 1.1
set xlabel '$\theta$ (rad)' offset 0,0.4
set ylabel 'warm-up $A$' offset 1,0
plot wu using 1:2 with lines lw 1.2 lc rgb '#c0392b' title 'numerical', \
     wu using 1:3 with lines lw 2 dt (6,3) lc rgb '#1f5fa8' title '(51)-form', \
     wu using 1:4 with lines lw 2 lc rgb '#1a9850' title 'averaging'
set key top left
set ylabel 'warm-up $\gamma$ (rad)' offset 1,0
plot wu using 1:5 with lines lw 1.2 lc rgb '#c0392b' notitle, \
     wu using 1:6 with lines lw 2 dt (6,3) lc rgb '#1f5fa8' notitle, \
     wu using 1:7 with lines lw 2 lc rgb '#1a9850' notitle
set xlabel '$\theta$ (deg), Case 1 during the slew' offset 0,0.4
set ylabel 'Case 1 $A_v$' offset 1,0
set key bottom right; set offsets 0, 0, 0, graph 0.35
plot c1 using 1:6 with lines lw 1.2 lc rgb '#c0392b' title 'numerical', \
     c1 using 1:7 with lines lw 2 dt (6,3) lc rgb '#1f5fa8' title '(51)'
set offsets 0, 0, 0, 0
set ylabel 'Case 1 $\gamma_v$ (rad)' offset 1,0
plot c1 using 1:8 with lines lw 1.2 lc rgb '#c0392b' notitle, \
     c1 using 1:9 with lines lw 2 dt (6,3) lc rgb '#1f5fa8' notitle
unset multiplot
