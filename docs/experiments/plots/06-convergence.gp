# Experiment 6: true relative error against BRDF evaluations, per method, broad and sharp lobe.
# usage: gnuplot -e "broad='e6-broad.csv'; sharp='e6-sharp.csv'; out='06-convergence.svg'" 06-convergence.gp
set encoding utf8
set terminal svg size 960,440 dynamic font "sans,12"
set output out
set datafile separator ","
set multiplot layout 1,2
set logscale xy
set format y "10^{%L}"
set format x "10^{%L}"
set grid
set xlabel "BRDF evaluations N"
set ylabel "true relative error"
set yrange [1e-16:3]
set key bottom left font ",10" spacing 0.9
set title "broad lobe: GGX α = 0.5, θ_o = 60°"
plot for [m in "gauss lobe adaptive mc-uniform mc-brdf qmc-sobol"] broad using (strcol(1) eq m ? $2 : NaN):3 with linespoints title m, \
     x > 30 ? 0.5 / sqrt(x) : NaN with lines dt 3 lc "black" title "N^{-1/2}"
set title "sharp lobe: GGX α = 0.01, θ_o = 60°"
plot for [m in "gauss lobe adaptive mc-uniform mc-brdf qmc-sobol"] sharp using (strcol(1) eq m ? $2 : NaN):3 with linespoints title m, \
     x > 30 ? 0.5 / sqrt(x) : NaN with lines dt 3 lc "black" title "N^{-1/2}"
unset multiplot
