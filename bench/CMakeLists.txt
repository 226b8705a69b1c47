# bench/clipkit_bench: every workload and its anchors in one binary
# (configure with the `bench` preset).
find_package(benchmark REQUIRED)
find_package(CGAL REQUIRED)
find_package(Boost REQUIRED)
find_package(GEOS 3.10 CONFIG REQUIRED)  # GEOSCoordSeq_copyFromBuffer_r is 3.10+
pkg_check_modules(POLYCLIPPING REQUIRED IMPORTED_TARGET polyclipping)  # Clipper1

# The CGAL anchors are one object library: it compiles once, and
# CGAL::CGAL's interface flags (-frounding-math) apply to it only, not to the
# translation units that time clipkit and the other anchors. Its link
# requirements (CGAL's GMP/MPFR) still reach clipkit_bench.
add_library(clipkit_bench_cgal OBJECT
  cgal_anchor.cpp
  cgal_polygon_anchor.cpp)
target_link_libraries(clipkit_bench_cgal PUBLIC clipkit PRIVATE CGAL::CGAL)
clipkit_warnings(clipkit_bench_cgal)

add_executable(clipkit_bench
  main.cpp
  line_clip_rect.cpp
  polygon_clip_rect.cpp
  polygon_anchors.cpp
  polygon_anchors_boost.cpp)
# Imported targets: their include directories are SYSTEM, so the anchor
# libraries' headers are exempt from -Wall -Wextra -Wpedantic -Werror.
target_link_libraries(clipkit_bench PRIVATE clipkit_bench_cgal clipkit benchmark::benchmark
                      Boost::headers GEOS::geos_c PkgConfig::POLYCLIPPING)
clipkit_warnings(clipkit_bench)
# Boost 1.74's geometry headers include a deprecated Boost header (a #pragma message).
set_source_files_properties(polygon_anchors_boost.cpp PROPERTIES
                            COMPILE_DEFINITIONS BOOST_ALLOW_DEPRECATED_HEADERS)
