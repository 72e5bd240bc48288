# Trip speed against spindle acceleration
# Written by rotspring; restyle freely.  Redraw from this folder:  gnuplot trip_fig13b_flex_beta.gp
# Another figure type: gnuplot -e "outfile='NAME.svg'" trip_fig13b_flex_beta.gp  (.png, .svg or .pdf)
# Data: trip_fig13b_flex_beta.dat (the comments in it name the columns).

# rotspring runs  gnuplot -c SCRIPT OUTFILE DATADIR
if (ARGC >= 2) { outfile = ARG1; datadir = ARG2 }
if (!exists("outfile")) outfile = 'trip_fig13b_flex_beta.png'
if (!exists("datadir")) datadir = '.'
data = datadir.'/'.'trip_fig13b_flex_beta.dat'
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

set title 'Trip speed against spindle acceleration' noenhanced font ',13'
set xlabel 'spindle acceleration β [rad/s²]' noenhanced
set ylabel 'trip speed [rpm]' noenhanced
set grid lc rgb '#dddddd'
set mxtics 2
set mytics 2
set border lw 1.2
set key top left box lc rgb '#bbbbbb' spacing 1.2
plot \
  data index 0 using 1:2 with linespoints lw 2 pt 7 ps 0.9 title 'time-domain simulation, quasi-static springs' noenhanced, \
  data index 1 using 1:2 with linespoints lw 2 dt 2 pt 4 ps 1 title 'paper''s estimate (P41)' noenhanced, \
  data index 2 using 1:2 with linespoints lw 2 pt 6 ps 1.5 title 'time-domain simulation, flexible springs' noenhanced
