# SPDX-License-Identifier: GPL-3.0-or-later
# figures/case.gp -- the quantities of the paper's Figs. 3-10, two cases side by side: pitch
# psi (top) and vibration u (bottom) over 1/12 orbit; the numerical integration of (12)-(15)
# a wide light band through every `stride`-th of the 1201 points (stride 1: all of them,
# over 50 per vibration period; tests/once_report.sh reads `stride` and checks >= 20), the
# closed form (51)/(52) a thin dark line on top: where the line leaves the band, the closed
# form fails (issue 30.7: dots, 300 of them, read as a second line); the end of the slew dashed.
# Called as: gnuplot -e "da='A.tsv'; db='B.tsv'; ka=1; kb=2; dta=DEG; dtb=DEG; out='...tex'" figures/case.gp
# data: `slewvop compare --format tsv` (theta psi_num psi_ana psi_lin u_num u_ana u_lin)
stride = 1
set terminal cairolatex pdf size 16cm,8cm
set output out
set grid lc rgb '#dddddd'
set xrange [0:30]
# y range: the data and 8 % either side, not rounded out to a tick (no label on a panel's edge)
set autoscale yfix
set offsets 0, 0, graph 0.08, graph 0.08
# about four labelled ticks: 1, 2 or 5 times a power of ten (the nearest)
tick(r) = (r/4 <= 0 ? 1 : (10**floor(log10(r/4)) * \
    (r/4/10**floor(log10(r/4)) <= 1.5 ? 1 : (r/4/10**floor(log10(r/4)) <= 3.5 ? 2 : \
    (r/4/10**floor(log10(r/4)) <= 7.5 ? 5 : 10)))))
set multiplot
L = 0.10; W = 0.385; G = 0.105
T = 0.93; H = 0.38; B = 0.12
# no legend: the caption says band, line and dashes (nothing drawn over the curves)
unset key
set xtics nomirror; set ytics nomirror
do for [c=0:1] {
    f = (c == 0 ? da : db); k = (c == 0 ? ka : kb); dt = (c == 0 ? dta : dtb)
    x0 = L + c*(W+G)
    set lmargin at screen x0; set rmargin at screen x0+W
    set arrow 1 from dt, graph 0 to dt, graph 1 nohead dt 2 lc rgb '#888888'
    stats f using 2 nooutput name 'P'
    set ytics tick(P_max - P_min)
    set title sprintf('Case %d', k) offset 0,-0.6
    set tmargin at screen T; set bmargin at screen T-H
    set ylabel '$\psi$ (rad)' offset 1,0
    unset xlabel; set format x ''; set format y '$%g$'
    plot f every stride using ($1*180/pi):2 with lines lw 5 lc rgb '#f2b8b0', \
         f using ($1*180/pi):3 with lines lw 1.1 lc rgb '#1f3f88'
    unset title
    stats f using 5 nooutput name 'U'
    set ytics tick(U_max - U_min)
    set tmargin at screen T-H-0.03; set bmargin at screen B
    set ylabel '$u$ (tip deflection$/l$)' offset 1,0
    set xlabel '$\theta$ (deg)' offset 0,0.3; set format x '%g'
    plot f every stride using ($1*180/pi):5 with lines lw 5 lc rgb '#f2b8b0', \
         f using ($1*180/pi):6 with lines lw 1.1 lc rgb '#1f3f88'
}
unset multiplot
