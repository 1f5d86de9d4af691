# Experiment 7: deviation of a 60-degree N-BK7 prism against wavelength.
# usage: gnuplot -e "data='e7.csv'; out='07-prism.svg'" 07-prism.gp
set encoding utf8
set terminal svg size 720,400 dynamic font "sans,12"
set output out
set datafile separator ","
set key top right
set grid
set xlabel "wavelength λ [nm]"
set ylabel "deviation δ [deg]"
set y2label "refractive index n"
set ytics nomirror
set y2tics
plot data using 1:3 with linespoints pt 7 title "deviation δ (θ_1 = 50°)", \
     data using 1:2 axes x1y2 with lines dt 2 lw 2 title "n(λ), Sellmeier (right axis)"
