# Spring seat forces, flexible springs (24 elements each)
# Written by rotspring; restyle freely.  Redraw from this folder:  gnuplot trip_flexible_springs.gp
# Another figure type: gnuplot -e "outfile='NAME.svg'" trip_flexible_springs.gp  (.png, .svg or .pdf)
# Data: trip_flexible_springs.dat (the comments in it name the columns).

# rotspring runs  gnuplot -c SCRIPT OUTFILE DATADIR
if (ARGC >= 2) { outfile = ARG1; datadir = ARG2 }
if (!exists("outfile")) outfile = 'trip_flexible_springs.png'
if (!exists("datadir")) datadir = '.'
data = datadir.'/'.'trip_flexible_springs.dat'
figtype = strlen(outfile) > 4 ? outfile[strlen(outfile) - 2:] : 'png'
if (figtype eq 'svg') {
    set terminal svg size 1100,900 enhanced font 'DejaVu Sans,12' background 'white'
} else {
    if (figtype eq 'pdf') {
        set terminal pdfcairo size 11in,9in enhanced font 'DejaVu Sans,12'
    } else {
        set terminal pngcairo size 1100,900 enhanced font 'DejaVu Sans,12'
    }
}
set output outfile
set encoding utf8
set datafile missing '?'

set title 'Spring seat forces, flexible springs (24 elements each)' noenhanced font ',13'
set xlabel 'spindle speed [rpm]' noenhanced
set ylabel 'compressive seat force [N]' noenhanced
set grid lc rgb '#dddddd'
set mxtics 2
set mytics 2
set border lw 1.2
set key top left box lc rgb '#bbbbbb' spacing 1.2
set xrange [3294.277156:3311.27119]
plot \
  data index 0 using 1:2 with lines lw 2 lc rgb '#1f77b4' title 'outer spring, on the outer plunger' noenhanced, \
  data index 1 using 1:2 with lines lw 2 dt 2 lc rgb '#1f77b4' title 'outer spring, on the bushing' noenhanced, \
  data index 2 using 1:2 with lines lw 2 lc rgb '#d62728' title 'inner spring, on the inner plunger' noenhanced, \
  data index 3 using 1:2 with lines lw 2 dt 2 lc rgb '#d62728' title 'inner spring, on the back cover' noenhanced
