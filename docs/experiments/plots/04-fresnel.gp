# Experiment 4: Fresnel reflectance, exact vs Schlick, for N-BK7 glass and gold.
# usage: gnuplot -e "glass='e4-glass.csv'; gold='e4-gold.csv'; out='04-fresnel.svg'" 04-fresnel.gp
set encoding utf8
set terminal svg size 900,420 dynamic font "sans,12"
set output out
set datafile separator ","
set multiplot layout 1,2
set key at graph 0.03, graph 0.84 left top spacing 0.9 font ",10"
set grid
set xlabel "angle of incidence θ [deg]"
set ylabel "reflectance R"
set yrange [0:1]
set xrange [0:90]
set title "against angle"
plot glass using 1:2 with lines lw 2 title "N-BK7, exact", \
     glass using 1:3 with lines dt 2 lw 2 title "N-BK7, Schlick", \
     glass using 1:4 with lines lw 1 title "N-BK7, R_p", \
     gold using 1:2 with lines lw 2 title "Au 450 nm, exact", \
     gold using 1:3 with lines dt 2 lw 2 title "Au 450 nm, Schlick", \
     gold using 1:4 with lines lw 2 title "Au 650 nm, exact", \
     gold using 1:5 with lines dt 2 lw 2 title "Au 650 nm, Schlick"
set title "gold at normal incidence against wavelength"
set xlabel "wavelength λ [nm]"
set xrange [380:780]
set key bottom right
plot "e4-gold-spectrum.csv" using 1:2 every ::0 with linespoints pt 7 ps 0.5 title "Au, R(0°)"
unset multiplot
