# Plunger lifts against spindle speed (beta = 20 rad/s^2, closed-form springs)
# Written by rotspring; restyle freely. Regenerate from this folder: gnuplot trip_fig13a.gp

if (!exists("outfile")) outfile = "trip_fig13a.png"
if (!exists("datadir")) datadir = "."
data = datadir."/trip_fig13a.dat"
set terminal pngcairo size 1100,900 enhanced font "DejaVu Sans,12"
set output outfile
set encoding utf8
set datafile missing "?"
set title "Plunger lifts against spindle speed (beta = 20 rad/s^2, closed-form springs)" font ",13"
set xlabel "spindle speed [rpm]"
set ylabel "displacement from rest [mm]"
set grid lc rgb "#dddddd"
set mxtics 2
set mytics 2
set border lw 1.2
set key top left box lc rgb "#bbbbbb" spacing 1.2
set xrange [3279.644863:3313.984089]
set arrow from 3000, graph 0 to 3000, graph 1 nohead dt 3 lc rgb "#888888"
set label "(a)" at 3000, graph 0.95 offset 0.5,0 tc rgb "#555555"
set arrow from 3299.2673, graph 0 to 3299.2673, graph 1 nohead dt 3 lc rgb "#888888"
set label "(b)" at 3299.2673, graph 0.95 offset 0.5,0 tc rgb "#555555"
set arrow from 3302.1382, graph 0 to 3302.1382, graph 1 nohead dt 3 lc rgb "#888888"
set label "(c)" at 3302.1382, graph 0.95 offset 0.5,0 tc rgb "#555555"
set arrow from 3308.3402, graph 0 to 3308.3402, graph 1 nohead dt 3 lc rgb "#888888"
set label "(d)" at 3308.3402, graph 0.95 offset 0.5,0 tc rgb "#555555"
plot \
  data index 0 using 1:2 with lines lw 2.5 lc rgb "#1f77b4" title "outer plunger lift q_1", \
  data index 1 using 1:2 with lines lw 2.5 lc rgb "#d62728" title "inner plunger lift q_1 + q_2"
