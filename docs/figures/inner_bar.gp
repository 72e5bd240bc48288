# Figure-11-style comparison written by rotspring verify; restyle freely.
# Regenerate from this folder with:  gnuplot inner_bar.gp
# Data: inner_bar.dat (see the comments in it for the columns).

if (!exists("outfile")) outfile = "inner_bar.png"
data = "inner_bar.dat"
if (!exists("datadir")) datadir = "."
data = datadir."/".data

set terminal pngcairo size 1100,900 enhanced font "DejaVu Sans,12"
set output outfile
set datafile missing "?"
set encoding utf8

# colours per rotation-centre offset
c0 = "#1f77b4"
c1 = "#d62728"
c2 = "#2ca02c"

set multiplot title "Rotating spring \"inner\": bar model against the closed form  (k = 4.695 N/mm, m_s = 5.95 g, l = 6 mm)" font ",13"
set lmargin at screen 0.10
set rmargin at screen 0.74
set tmargin at screen 0.92
set bmargin at screen 0.40
set grid lc rgb "#dddddd"
set border lw 1.2
set mxtics 2
set mytics 2
set format x ""
set ylabel "seat force C [N]"
set key outside right top vertical Left reverse samplen 2.5 spacing 1.2 box lc rgb "#bbbbbb"
plot \
  data index 1 using 1:3 with lines lw 2 lc rgb c0 title "z_a = -17 mm", \
  data index 1 using 1:2 with lines lw 2 dt 2 lc rgb c0 notitle, \
  data index 0 using 1:3 with points pt 7 ps 1.1 lc rgb c0 notitle, \
  data index 0 using 1:2 with points pt 4 ps 1.1 lc rgb c0 notitle, \
  data index 3 using 1:3 with lines lw 2 lc rgb c1 title "z_a = 0 mm", \
  data index 3 using 1:2 with lines lw 2 dt 2 lc rgb c1 notitle, \
  data index 2 using 1:3 with points pt 7 ps 1.1 lc rgb c1 notitle, \
  data index 2 using 1:2 with points pt 4 ps 1.1 lc rgb c1 notitle, \
  data index 5 using 1:3 with lines lw 2 lc rgb c2 title "z_a = 10 mm", \
  data index 5 using 1:2 with lines lw 2 dt 2 lc rgb c2 notitle, \
  data index 4 using 1:3 with points pt 7 ps 1.1 lc rgb c2 notitle, \
  data index 4 using 1:2 with points pt 4 ps 1.1 lc rgb c2 notitle, \
  keyentry with lines lw 2 lc rgb "black" title "formula, striking", \
  keyentry with lines lw 2 dt 2 lc rgb "black" title "formula, adjusting", \
  keyentry with points pt 7 lc rgb "black" title "FE, striking", \
  keyentry with points pt 4 lc rgb "black" title "FE, adjusting"

set tmargin at screen 0.37
set bmargin at screen 0.08
set format x "%g"
set xlabel "spin speed [rpm]"
set ylabel "(FE − formula) / kl [%]"
unset key
plot \
  data index 0 using 1:7 with linespoints lw 1.5 pt 7 ps 0.9 lc rgb c0, \
  data index 0 using 1:6 with linespoints lw 1.5 dt 2 pt 4 ps 0.9 lc rgb c0, \
  data index 2 using 1:7 with linespoints lw 1.5 pt 7 ps 0.9 lc rgb c1, \
  data index 2 using 1:6 with linespoints lw 1.5 dt 2 pt 4 ps 0.9 lc rgb c1, \
  data index 4 using 1:7 with linespoints lw 1.5 pt 7 ps 0.9 lc rgb c2, \
  data index 4 using 1:6 with linespoints lw 1.5 dt 2 pt 4 ps 0.9 lc rgb c2
unset multiplot
