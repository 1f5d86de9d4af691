# Experiment 5: Delta E 2000 between the RGB and spectral models per test colour and illuminant.
# usage: gnuplot -e "data='e5.csv'; out='05-rgb-vs-spectral.svg'" 05-rgb-vs-spectral.gp
set encoding utf8
set terminal svg size 900,420 dynamic font "sans,12"
set output out
set datafile separator ","
set style data histograms
set style histogram clustered gap 1
set style fill solid 0.8 border -1
set boxwidth 0.9
set key top left
set grid ytics
set ylabel "ΔE2000, RGB model against the spectrum"
set xtics rotate by 45 right
plot data using 3:xtic(1) title "A", '' using 4 title "F2", '' using 5 title "F11", '' using 2 title "D65 (0: the RGB model's white)"
