# Experiment 2: reflected radiance against viewing angle, Lambert vs GGX, at fixed irradiance.
# usage: gnuplot -e "data='e2.csv'; out='02-radiance-invariance.svg'" 02-radiance-invariance.gp
set encoding utf8
set terminal svg size 720,420 dynamic font "sans,12"
set output out
set datafile separator ","
set key below horizontal
set xlabel "viewing angle θ_o [deg] (light at θ_i = 30 deg, opposite azimuth)"
set ylabel "reflected radiance L_o [W m^{-2} sr^{-1}]"
set logscale y
set grid
plot data using 1:2 with linespoints pt 7 title "Lambert, ρ = 0.8", \
     data using 1:3 with linespoints pt 5 title "GGX, α = 0.1 (no Fresnel)", \
     data using 1:4 with lines dt 2 lw 2 title "ρ E / π"
