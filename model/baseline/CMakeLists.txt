# decas_baseline: what decas is measured against -- adaptive chord segmentation of the Bezier
# segments on the host and a Bresenham/DDA line interpolator (bench/decas_bench_vs_chords,
# `decas run --interpolator chords`).
decas_library(baseline SOURCES src/chords.cpp PUBLIC decas_kernel PRIVATE decas_geometry)
