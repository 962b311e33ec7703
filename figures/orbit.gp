# SPDX-License-Identifier: GPL-3.0-or-later
# figures/orbit.gp -- whole-orbit pitch of Cases 1-4, two cases a row: for each case
# the pitch psi (closed form (51)/(52) a line, the numerical integration of (12)-(15)
# open circles, every 80th of the 4001 points) and under it, on its own axis, the
# error closed form minus numerical, scaled by the power of ten that makes its
# ticks plain numbers, its title giving the scale and its largest |value| (from the
# data: the caption says what to see, the panel gives the number); the end of the slew dashed.
# About four labelled ticks a panel (no tick labels overprint: each panel has its own
# range, the offsets keep the curve off the frame).
# Called as: gnuplot -e "dir='build/report/data'; out='...tex'" figures/orbit.gp
# dir/orbitN.tsv: theta psi_num psi_ana psi_lin u_num u_ana u_lin; dir/slewN.txt: Delta theta (deg)
set terminal cairolatex pdf size 15cm,13.5cm
set output out
set xrange [0:360]
set xtics 60 nomirror
set ytics nomirror
set grid lc rgb '#dddddd'
unset key
set autoscale yfix
set offsets 0, 0, graph 0.1, graph 0.1
tick(r, n) = (r/n <= 0 ? 1 : (10**floor(log10(r/n)) * \
    (r/n/10**floor(log10(r/n)) <= 1.5 ? 1 : (r/n/10**floor(log10(r/n)) <= 3.5 ? 2 : \
    (r/n/10**floor(log10(r/n)) <= 7.5 ? 5 : 10)))))
mx(a, b) = (abs(a) > abs(b) ? abs(a) : abs(b))
set multiplot
L = 0.11; W = 0.37; G = 0.12
T = 0.96; B = 0.065; Hc = (T - B)/2; Hp = 0.5*Hc; He = 0.24*Hc; Ge = 0.045
do for [k=1:4] {
    f = sprintf('%s/orbit%d.tsv', dir, k)
    dt = real(system(sprintf("cat %s/slew%d.txt", dir, k)))
    c = (k - 1) % 2; r = (k - 1)/2
    x0 = L + c*(W+G); top = T - r*Hc
    set lmargin at screen x0; set rmargin at screen x0+W
    set arrow 1 from dt, graph 0 to dt, graph 1 nohead dt 2 lc rgb '#888888'
    stats f using 2 nooutput name 'P'
    stats f using ($3-$2) nooutput name 'E'
    ee = floor(log10(mx(E_min, E_max)))
    set title sprintf('Case %d', k) offset 0,-0.7
    set tmargin at screen top - 0.01; set bmargin at screen top - 0.01 - Hp
    set ytics tick(P_max - P_min, 2.5)
    set ylabel '$\psi$ (rad)' offset 1,0
    set format x ''; unset xlabel; set format y '$%g$'
    plot f using ($1*180/pi):3 with lines lw 1.5 lc rgb '#1f5fa8', \
         f every 80 using ($1*180/pi):2 with points pt 6 ps 0.35 lw 0.8 lc rgb '#c0392b'
    unset title
    set tmargin at screen top - 0.01 - Hp - Ge; set bmargin at screen top - 0.01 - Hp - Ge - He
    set ytics tick((E_max - E_min)/10**ee, 2)
    set ylabel 'error' offset 0.3,0
    set title sprintf('error, $10^{%d}$ rad (largest $%.2g$)', ee, mx(E_min, E_max)/10**ee) offset 0,-0.9
    if (r == 1) { set xlabel '$\theta$ (deg)' offset 0,0.3; set format x '%g' }
    plot f using ($1*180/pi):(($3-$2)/10**ee) with lines lw 1.2 lc rgb '#27ae60'
    unset title
}
unset multiplot
