# Experiment 3: reflected fraction of incident light against theta_i for the lecture's Phong, normalised Phong, GGX.
# usage: gnuplot -e "data='e3.csv'; out='03-phong-albedo.svg'" 03-phong-albedo.gp
set encoding utf8
set terminal svg size 720,440 dynamic font "sans,12"
set output out
set datafile separator ","
set key below horizontal maxrows 2
set xlabel "angle of incidence θ_i [deg]"
set ylabel "reflected fraction ρ_i(θ_i)"
set yrange [0:2]
set grid
set arrow from 0,1 to 90,1 nohead dt 3 lw 2
plot data using 1:2 with linespoints pt 7 title "lecture Phong, n = 1", \
     data using 1:3 with linespoints pt 7 title "lecture Phong, n = 10", \
     data using 1:4 with linespoints pt 5 title "normalised Phong, n = 1", \
     data using 1:5 with linespoints pt 5 title "normalised Phong, n = 10", \
     data using 1:6 with linespoints pt 9 title "GGX, α = 0.3"
