# decas_planner: the host-side path planner of the feed governor (docs/feed.md): arc length,
# junction speeds, trapezoid profiles, in floating point. Above the kernel and the geometry.
decas_library(planner SOURCES
  src/arc_length.cpp
  src/feed_plan.cpp
  PUBLIC decas_kernel PRIVATE decas_geometry)
