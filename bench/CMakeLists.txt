# bench/clipkit_bench: every workload and its anchors in one binary
# (configure with the `bench` preset).
find_package(benchmark REQUIRED)
find_package(CGAL REQUIRED)

# The CGAL anchors are one translation unit in an object library: it compiles
# once, and CGAL::CGAL's interface flags (-frounding-math) apply to it only, not
# to the translation units that time clipkit and the naive baselines. Its link
# requirements (CGAL's GMP/MPFR) still reach clipkit_bench.
add_library(clipkit_bench_cgal OBJECT cgal_anchor.cpp)
target_link_libraries(clipkit_bench_cgal PUBLIC clipkit PRIVATE CGAL::CGAL)
clipkit_warnings(clipkit_bench_cgal)

add_executable(clipkit_bench
  main.cpp
  line_clip_rect.cpp)
target_link_libraries(clipkit_bench PRIVATE clipkit_bench_cgal clipkit benchmark::benchmark)
clipkit_warnings(clipkit_bench)
