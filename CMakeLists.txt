cmake_minimum_required(VERSION 3.25)
project(clipkit VERSION 0.1.0 DESCRIPTION "Robust clipping, tessellation and rasterization"
        LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
include(GNUInstallDirs)

option(CLIPKIT_WERROR "Treat warnings as errors" OFF)
option(CLIPKIT_BUILD_TESTS "Build unit and property tests (needs CGAL, GTest, RapidCheck)" ON)
option(CLIPKIT_BUILD_ORACLE "Build the CGAL-backed oracle library" ON)
option(CLIPKIT_BUILD_APPS "Build the clipkit command-line tool" ON)
option(CLIPKIT_BUILD_BENCH "Build bench/clipkit_bench (needs Google Benchmark and anchors)" OFF)
option(CLIPKIT_BUILD_FUZZ "Build libFuzzer harnesses (clang only)" OFF)
option(CLIPKIT_INSTALL "Generate install rules" ON)
option(CLIPKIT_WITH_IO "Build the io module (WKT, images); the CLI needs it" ON)
option(CLIPKIT_BUILD_C_API "Build libclipkit.so, the C API (include/clipkit/clipkit.h)" ON)
# The Python module needs pybind11 (Debian: pybind11-dev, python3-dev) and the oracle.
set(CLIPKIT_BUILD_PYTHON AUTO CACHE STRING "Build the Python module clipkit (ON, OFF, AUTO: when pybind11 is found)")

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# Warnings for clipkit's own targets.
function(clipkit_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic
                         $<$<BOOL:${CLIPKIT_WERROR}>:-Werror>)
endfunction()

find_package(PkgConfig REQUIRED)
pkg_check_modules(CLIPKIT_GMP REQUIRED IMPORTED_TARGET gmpxx gmp)

# ---- the library ----
file(GLOB CLIPKIT_CLIP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/clip/*.cpp)
file(GLOB CLIPKIT_RASTER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/raster/*.cpp)
file(GLOB CLIPKIT_TESS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/tess/*.cpp)
set(CLIPKIT_IO_SOURCES "")
if(CLIPKIT_WITH_IO)
  file(GLOB CLIPKIT_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/io/*.cpp)
  find_package(PNG REQUIRED)  # io/image: PNG output
endif()
add_library(clipkit
  src/core/rational.cpp
  src/core/gmp_memory.cpp
  src/core/expansion.cpp
  src/core/kernel.cpp
  src/core/lazy.cpp
  src/core/parallel.cpp
  ${CLIPKIT_CLIP_SOURCES}
  ${CLIPKIT_RASTER_SOURCES}
  ${CLIPKIT_TESS_SOURCES}
  ${CLIPKIT_IO_SOURCES})
add_library(clipkit::clipkit ALIAS clipkit)
target_include_directories(clipkit PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
find_package(Threads REQUIRED)  # core/parallel: batch calls
target_link_libraries(clipkit PUBLIC PkgConfig::CLIPKIT_GMP Threads::Threads)
if(CLIPKIT_WITH_IO)
  target_link_libraries(clipkit PRIVATE PNG::PNG)
endif()
clipkit_warnings(clipkit)
# Every float-kernel rounding is the one docs/ALGORITHMS.md bounds: no fused
# multiply-add may replace a product and a sum, whatever -march a build uses
# (the vectorized batch clip and the scalar clipper must round alike).
target_compile_options(clipkit PRIVATE -ffp-contract=off)
# line_batch.cpp passes AVX vectors between inlined internal functions; GCC's
# note that such a calling convention changed in GCC 4.6 does not apply.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/clip/line_batch.cpp
                            PROPERTIES COMPILE_OPTIONS -Wno-psabi)
target_compile_features(clipkit PUBLIC cxx_std_20)
set_target_properties(clipkit PROPERTIES POSITION_INDEPENDENT_CODE ON)

# ---- the C API: libclipkit.so (SONAME libclipkit.so.0), only ck_* exported ----
# The static C++ library goes in whole behind a version script, so no C++
# symbol (clipkit's, GMP's C++ wrappers', the standard library's template
# instances) leaks into the ABI.
if(CLIPKIT_BUILD_C_API)
  add_library(clipkit_c SHARED src/capi/capi.cpp)
  add_library(clipkit::c ALIAS clipkit_c)
  target_link_libraries(clipkit_c PRIVATE clipkit)
  target_include_directories(clipkit_c PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  set_target_properties(clipkit_c PROPERTIES
    OUTPUT_NAME clipkit VERSION ${PROJECT_VERSION} SOVERSION 0
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
    LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/capi/clipkit.map)
  target_link_options(clipkit_c PRIVATE
    -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/src/capi/clipkit.map -Wl,--exclude-libs,ALL)
  # Every symbol resolved at link time, except in sanitizer builds, where the
  # runtime comes with the executable.
  if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize" OR CMAKE_SHARED_LINKER_FLAGS MATCHES "-fsanitize")
    target_link_options(clipkit_c PRIVATE -Wl,--no-undefined)
  endif()
  clipkit_warnings(clipkit_c)
endif()

# ---- testing helpers (header-only, over RapidCheck) ----
find_package(rapidcheck QUIET)
if(rapidcheck_FOUND)
  add_library(clipkit_testing INTERFACE)
  add_library(clipkit::testing ALIAS clipkit_testing)
  target_include_directories(clipkit_testing INTERFACE
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(clipkit_testing INTERFACE clipkit rapidcheck)
endif()

if(CLIPKIT_BUILD_ORACLE OR CLIPKIT_BUILD_TESTS)
  add_subdirectory(oracle)
endif()
# The system's interpreter, where Debian's python3-numpy and friends are (a
# pyenv or virtualenv python3 earlier on PATH may lack them); override with
# -DPython_EXECUTABLE=...
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the Python module")
endif()
set(PYBIND11_FINDPYTHON ON)
if(CLIPKIT_BUILD_PYTHON STREQUAL "AUTO")
  find_package(pybind11 CONFIG QUIET)
  if(pybind11_FOUND AND TARGET clipkit_oracle AND CLIPKIT_WITH_IO)
    set(_clipkit_python ON)
  else()
    set(_clipkit_python OFF)
  endif()
else()
  set(_clipkit_python ${CLIPKIT_BUILD_PYTHON})
endif()
if(_clipkit_python)
  add_subdirectory(python)
endif()
if(CLIPKIT_BUILD_APPS AND CLIPKIT_WITH_IO)
  add_subdirectory(apps/clipkit)
endif()
if(CLIPKIT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CLIPKIT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(CLIPKIT_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()

if(CLIPKIT_INSTALL)
  include(cmake/install.cmake)
endif()
