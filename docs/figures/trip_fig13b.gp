# Trip speed against spindle.acceleration
# Written by rotspring; restyle freely. Regenerate from this folder: gnuplot trip_fig13b.gp

if (!exists("outfile")) outfile = "trip_fig13b.png"
if (!exists("datadir")) datadir = "."
data = datadir."/trip_fig13b.dat"
set terminal pngcairo size 1100,900 enhanced font "DejaVu Sans,12"
set output outfile
set encoding utf8
set datafile missing "?"
set title "Trip speed against spindle.acceleration" font ",13"
set xlabel "spindle.acceleration [SI units]"
set ylabel "speed [rpm]"
set grid lc rgb "#dddddd"
set mxtics 2
set mytics 2
set border lw 1.2
set key top left box lc rgb "#bbbbbb" spacing 1.2
plot \
  data index 0 using 1:2 with linespoints lw 2 pt 7 ps 0.9 title "time-domain simulation", \
  data index 1 using 1:2 with linespoints lw 2 dt 2 pt 4 ps 1 title "paper's estimate (P41)", \
  data index 2 using 1:2 with lines lw 1.5 dt 3 lc rgb "#555555" title "inner plunger onset {/Symbol w}_2"
