# decas_analysis: closure, contour and axis errors of step streams; the SVG plot.
decas_library(analysis SOURCES
  src/analyse.cpp
  src/curve_distance.cpp
  src/plot.cpp
  src/segment_stats.cpp
  PUBLIC decas_kernel decas_formats PRIVATE decas_geometry)
