# decas_geometry: floating-point Bezier evaluation, subdivision, flatness.
decas_library(geometry SOURCES src/bezier.cpp PUBLIC decas_kernel)
