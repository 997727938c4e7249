# decas_analysis: closure, contour and axis errors of step streams; the feed of governed runs
# (on the planner's arc lengths); the SVG plot.
decas_library(analysis SOURCES
  src/analyse.cpp
  src/curve_distance.cpp
  src/feed_measure.cpp
  src/plot.cpp
  src/segment_stats.cpp
  PUBLIC decas_kernel decas_formats decas_planner PRIVATE decas_geometry)
