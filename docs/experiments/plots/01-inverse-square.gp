# Experiment 1: irradiance on the axis of a Lambertian disk, closed form vs point source.
# usage: gnuplot -e "data='e1.csv'; out='01-inverse-square.svg'" 01-inverse-square.gp
set encoding utf8
set terminal svg size 720,420 dynamic font "sans,12"
set output out
set datafile separator ","
set key below horizontal
set logscale xy
set xlabel "distance d / disk radius R"
set ylabel "irradiance E [W m^-2]"
set y2label "E_{disk} / E_{point}"
set y2range [0:1.05]
set y2tics 0.2
set ytics nomirror
set grid
plot data using 2:3 with linespoints pt 7 title "disk, closed form", \
     data using 2:4 with lines dt 2 lw 2 title "point source I/d^2", \
     data using 2:5 axes x1y2 with linespoints pt 5 title "ratio (right axis)"
