# Adjustment chart: trip speed against bushing setting
# Written by rotspring; restyle freely. Regenerate from this folder: gnuplot trip_adjust.gp

if (!exists("outfile")) outfile = "trip_adjust.png"
if (!exists("datadir")) datadir = "."
data = datadir."/trip_adjust.dat"
set terminal pngcairo size 1100,900 enhanced font "DejaVu Sans,12"
set output outfile
set encoding utf8
set datafile missing "?"
set title "Adjustment chart: trip speed against bushing setting" font ",13"
set xlabel "adjusting bushing [turns of 1 mm pitch, + = plungers outward]"
set ylabel "trip speed [rpm]"
set grid lc rgb "#dddddd"
set mxtics 2
set mytics 2
set border lw 1.2
set key top right box lc rgb "#bbbbbb" spacing 1.2
set arrow from 0.027556321, graph 0 to 0.027556321, 3300 nohead dt 2 lc rgb "#d62728"
set label "0.028 turns for 3300 rpm" at 0.027556321, 3300 offset 1,1 tc rgb "#d62728"
plot \
  data index 0 using 1:2 with linespoints lw 2 pt 7 ps 0.9 title "trip speed"
