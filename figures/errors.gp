# figures/errors.gp -- error of the closed form (analytic - numerical) of psi
# and u against theta over 1/12 orbit, one panel per case.
# Called as: gnuplot -e "dir='build/report/data'; out='...tex'" figures/errors.gp
set terminal cairolatex pdf size 16cm,20cm
set output out
set multiplot layout 4,2
set xrange [0:30]
set grid lc rgb '#dddddd'
set key top left samplen 1.5
set format y '$%.1t{\times}10^{%T}$'
do for [k=1:8] {
    f = sprintf('%s/case%d.tsv', dir, k)
    set title sprintf('Case %d', k) offset 0,-0.8
    if (k >= 7) { set xlabel '$\theta$ (deg)' } else { unset xlabel }
    if (k % 2 == 1) { set ylabel 'closed form $-$ numerical' } else { unset ylabel }
    # about four labelled tics: step from the data range
    stats f using ($3-$2) nooutput name 'P'
    stats f using ($6-$5) nooutput name 'U'
    lo = (P_min < U_min ? P_min : U_min); hi = (P_max > U_max ? P_max : U_max)
    r = hi - lo; base = 10**floor(log10(r)); step = base/5
    if (r/step > 6) { step = base/2 }
    if (r/step > 6) { step = base }
    if (r/step > 6) { step = 2*base }
    set ytics step
    plot f using ($1*180/pi):($3-$2) with lines lw 1.5 lc rgb '#1f5fa8' title '$\psi$', \
         f using ($1*180/pi):($6-$5) with lines lw 1.5 dt 2 lc rgb '#27ae60' title '$u$ (dashed)'
}
unset multiplot
