# bench/clipkit_bench: every workload and its anchors in one binary
# (configure with the `bench` preset).
find_package(benchmark REQUIRED)
find_package(CGAL REQUIRED)
find_package(Boost REQUIRED)
find_package(GEOS 3.10 CONFIG REQUIRED)  # GEOSCoordSeq_copyFromBuffer_r is 3.10+
pkg_check_modules(POLYCLIPPING REQUIRED IMPORTED_TARGET polyclipping)  # Clipper1
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)  # Mesa's llvmpipe, off-screen
pkg_check_modules(GLU REQUIRED IMPORTED_TARGET glu)  # the GLU tessellator (libtess)
if(NOT TARGET clipkit_oracle)
  message(FATAL_ERROR "the bench needs the oracle (tessellate's reference areas): "
                      "configure with CLIPKIT_BUILD_ORACLE=ON")
endif()

# The CGAL anchors are one object library: it compiles once, and
# CGAL::CGAL's interface flags (-frounding-math) apply to it only, not to the
# translation units that time clipkit and the other anchors. Its link
# requirements (CGAL's GMP/MPFR, GLU) still reach clipkit_bench.
# tess_anchors.cpp holds both tessellate anchors (CGAL's triangulation and
# GLU's tessellator); GLU's tessellator calls no GL function, and libGLU
# pulls in only GLVND's libOpenGL, not the libGL that OSMesa's contexts avoid.
add_library(clipkit_bench_cgal OBJECT
  cgal_anchor.cpp
  cgal_boolean_anchor.cpp
  cgal_polygon_anchor.cpp
  tess_anchors.cpp)
target_link_libraries(clipkit_bench_cgal PUBLIC clipkit PRIVATE CGAL::CGAL PkgConfig::GLU)
clipkit_warnings(clipkit_bench_cgal)

# The Cairo and OSMesa anchors likewise: one translation unit, so their
# include paths (glib, pixman, ...) stay out of the others. GL entry points
# come from OSMesaGetProcAddress, so libGL is not linked.
add_library(clipkit_bench_raster_anchors OBJECT raster_anchors.cpp)
target_link_libraries(clipkit_bench_raster_anchors PUBLIC clipkit
                      PRIVATE PkgConfig::CAIRO PkgConfig::OSMESA)
clipkit_warnings(clipkit_bench_raster_anchors)

# heap_counter.cpp (both executables) replaces the global operator new /
# delete family and GMP's memory functions with versions that count the heap
# of one measured call on its thread (bench/heap_counter.hpp): the
# peak_bytes / kept_bytes counters of the boolean and tessellate rows, and
# clipkit_bench_boolean_memory's table. Not measuring, an allocation costs
# one thread-local flag test more.
add_executable(clipkit_bench
  main.cpp
  heap_counter.cpp
  line_clip_rect.cpp
  polygon_clip_rect.cpp
  polygon_anchors.cpp
  polygon_anchors_boost.cpp
  raster_fill.cpp
  raster_triangles.cpp
  pipeline_painter.cpp
  pipeline_mesh.cpp
  tessellate.cpp
  boolean.cpp
  batch.cpp
  capi.cpp
  boolean_offgrid.cpp
  io_wkt.cpp
  boolean_anchors.cpp
  boolean_anchors_boost.cpp)
# Imported targets: their include directories are SYSTEM, so the anchor
# libraries' headers are exempt from -Wall -Wextra -Wpedantic -Werror.
target_link_libraries(clipkit_bench PRIVATE clipkit_bench_cgal clipkit_bench_raster_anchors
                      clipkit clipkit_oracle benchmark::benchmark Boost::headers GEOS::geos_c
                      PkgConfig::POLYCLIPPING clipkit_c)
clipkit_warnings(clipkit_bench)
# Boost 1.74's geometry headers include a deprecated Boost header (a #pragma message).
set_source_files_properties(polygon_anchors_boost.cpp boolean_anchors_boost.cpp PROPERTIES
                            COMPILE_DEFINITIONS BOOST_ALLOW_DEPRECATED_HEADERS)
# bg::intersection(polygon, polygon) inlines Boost's rescale policy, whose
# `factor` GCC 12 flags as maybe-uninitialized from inside the (system)
# header; the warning is Boost's, not ours.
set_source_files_properties(boolean_anchors_boost.cpp polygon_anchors_boost.cpp PROPERTIES
                            COMPILE_OPTIONS -Wno-maybe-uninitialized)
# The boolean workloads compare clipkit_exact with the CGAL oracle's
# reference_boolean_area when the oracle has it.
if(EXISTS ${PROJECT_SOURCE_DIR}/oracle/src/boolean_oracle.cpp)
  set_source_files_properties(boolean.cpp PROPERTIES
                              COMPILE_DEFINITIONS CLIPKIT_BENCH_HAVE_BOOLEAN_ORACLE=1)
endif()

# clipkit_bench_boolean_memory: bench/boolean.cpp again, as a tool that
# measures the peak heap of one Boolean call per workload with the same
# counter (heap_counter.cpp; see the end of boolean.cpp), without
# Google Benchmark's timing, the anchors but Clipper1, and the CGAL oracle.
add_executable(clipkit_bench_boolean_memory boolean.cpp boolean_anchors.cpp heap_counter.cpp)
target_compile_definitions(clipkit_bench_boolean_memory PRIVATE CLIPKIT_BENCH_BOOLEAN_MEMORY=1)
target_link_libraries(clipkit_bench_boolean_memory PRIVATE clipkit benchmark::benchmark
                      GEOS::geos_c PkgConfig::POLYCLIPPING)
clipkit_warnings(clipkit_bench_boolean_memory)
