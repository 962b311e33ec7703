# SPDX-License-Identifier: GPL-3.0-or-later
# figures/consistmap.gp -- where the linear beam without stiffening is off: the u difference of
# --model full (left) and --model derived (right) from --model consistent, max |u_m - u_cons| over
# half the peak-to-peak of u_cons over the slew and 1/12 orbit after it, on Case 1 with its slew
# rate Delta alpha/Delta theta and stiffness r_v varied (an 11 x 11 grid, scripts/consistent_study.py
# map).  Colour: the difference (log, viridis); a black frame: above thr (5 %); white stars: the
# paper's cases (rate, r_v): Cases 1, 2, 5, 6 (3, 60), 7 (4.5, 60), 8 (6, 60), 3, 4 (6, 120).
# Called as: gnuplot -e "data='...tsv'; out='...tex'; thr=0.05" figures/consistmap.gp
set terminal cairolatex pdf size 16cm,7.2cm
set output out
set multiplot layout 1,2 margins 0.115,0.85,0.16,0.90 spacing 0.075,0
set logscale xy
set logscale cb
set cbrange [1e-4:10]
set format cb '$10^{%T}$'
set palette defined (0 '#440154', 1 '#482878', 2 '#3e4989', 3 '#31688e', 4 '#26828e', 5 '#1f9e89', \
                     6 '#35b779', 7 '#6ece58', 8 '#b5de2b', 9 '#fde725')
set xrange [0.22:42]
set yrange [3.6:1400]
set xlabel '$\Delta\alpha/\Delta\theta$ (rad per rad of orbit)'
set ylabel '$r_v$ (cycles/orbit)' offset 0.5,0
set tics out
set key off
$cases << EOD
3 60
4.5 60
6 60
6 120
EOD
big(e) = e < 1e-4 ? 1e-4 : e
set title '\texttt{full} against \texttt{consistent}'
unset colorbox
plot data using 1:2:(big($3)) with points pt 5 ps 1.85 lc palette, \
     data using 1:($3 > thr ? $2 : NaN) with points pt 4 ps 1.85 lw 2 lc rgb '#000000', \
     $cases using 1:2 with points pt 3 ps 1.4 lw 3 lc rgb '#ffffff', \
     $cases using 1:2 with points pt 3 ps 1.4 lw 1 lc rgb '#000000'
set title '\texttt{derived} against \texttt{consistent}'
unset ylabel; set format y ''
set colorbox user origin 0.87,0.16 size 0.025,0.74
set cblabel '$\max|u_m-u_{\rm cons}|$ / half peak-to-peak' offset 1.0,0
plot data using 1:2:(big($4)) with points pt 5 ps 1.85 lc palette, \
     data using 1:($4 > thr ? $2 : NaN) with points pt 4 ps 1.85 lw 2 lc rgb '#000000', \
     $cases using 1:2 with points pt 3 ps 1.4 lw 3 lc rgb '#ffffff', \
     $cases using 1:2 with points pt 3 ps 1.4 lw 1 lc rgb '#000000'
unset multiplot
