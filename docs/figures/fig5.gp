# fig5.gp - Louge (2003) Fig. 5: h_stop(alpha) (Eq. 46) and ell + b for
# Pouliquen's system 1 (a1 theory), with the limiting angles.
#   build/figures docs/figures && gnuplot -e "dir='docs/figures'" docs/figures/fig5.gp
if (!exists("dir")) dir = 'docs/figures'
if (!exists("fig")) fig = 'fig5'
if (!exists("what")) what = "Fig. 5: Pouliquen's system 1, a_1 theory"
set datafile separator ','
set datafile columnheaders
lf = dir.'/'.fig.'_limits.csv'
stats lf using "alpha_min_deg" nooutput;       amin = STATS_min
stats lf using "alpha_max_deg" nooutput;       amax = STATS_min
stats lf using "alpha_max_basal_deg" nooutput; amb  = STATS_min
set terminal pngcairo size 900,600 enhanced font 'Sans,12'
set output dir.'/'.fig.'.png'
set multiplot
set title what.": heights of SFD flows"
set xlabel '{/Symbol a} (degrees)'
set ylabel 'h/d'
set xrange [floor(amin) - 1 : ceil(amax) + 4]
set yrange [0:20]
set key at graph 0.52, graph 0.985 box opaque font ',10' spacing 1.1 width 1
set arrow 1 from first amin, graph 0 to first amin, graph 1 nohead dt 2 lw 1.5 lc rgb 'gray30'
set arrow 2 from first amax, graph 0 to first amax, graph 1 nohead dt 2 lw 1.5 lc rgb 'gray30'
set label 1 sprintf('{/Symbol a}_{min} = %.1f°', amin) at first amin, graph 0.70 offset 0.5,0 front
set label 2 sprintf('{/Symbol a}_{max} = %.1f°', amax) at first amax, graph 0.88 offset 0.5,0 front
set label 3 sprintf("basal flows\nonly, up to\n{/Symbol a}'_{max} = %.1f°\n(inset)", amb) at first amax, graph 0.30 offset 0.5,0 front
set label 4 'no flow' at first (amin + amax)/2, graph 0.04 center front
set label 5 'three-layer SFD flows (h > ℓ + b)' at first (amin + amax)/2, graph 0.40 center front
plot dir.'/'.fig.'.csv' every ::0::398 using "alpha_deg":"h_stop":"ell_plus_b" with filledcurves fc rgb '#f0d8c0' fs solid 1.0 title 'h_{stop} < h < ℓ + b (not three-layer)', \
     '' using "alpha_deg":"h_stop" with lines lw 3.5 lc rgb '#0050a0' title 'h_{stop} (Eq. 46)', \
     '' using "alpha_deg":"ell_plus_b" with lines dt 2 lw 2.5 lc rgb '#c03000' title 'ℓ + b = h_{min}'
# (every ::0::398: the 399 rows with alpha < alpha_max, see examples/figures.c)
# inset: the whole range of basal flows, up to alpha'_max
unset label; unset arrow; unset title; unset key
set origin 0.50, 0.46
set size 0.40, 0.36
set xrange [floor(amin) - 1 : amb + 2]
set yrange [0:10]
set xtics 10 font ',9'
set ytics 5 font ',9'
set xlabel '{/Symbol a} (degrees)' font ',9' offset 0,0.8
set ylabel 'h/d' font ',9' offset 2,0
set object 1 rectangle from graph 0, graph 0 to graph 1, graph 1 behind fc rgb 'white' fs solid 1.0
set arrow 1 from first amin, graph 0 to first amin, graph 1 nohead dt 2 lw 1 lc rgb 'gray30'
set arrow 2 from first amax, graph 0 to first amax, graph 1 nohead dt 2 lw 1 lc rgb 'gray30'
set arrow 3 from first amb, graph 0 to first amb, graph 1 nohead dt 3 lw 1.5 lc rgb 'gray30'
set label 3 "{/Symbol a}'_{max}" at first amb, graph 0.85 right offset -0.3,0 font ',9' front
plot dir.'/'.fig.'.csv' using "alpha_deg":"h_stop" with lines lw 2 lc rgb '#0050a0', \
     '' using "alpha_deg":"ell_plus_b" with lines dt 2 lw 1.5 lc rgb '#c03000'
unset multiplot
