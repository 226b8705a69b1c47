find_package(GTest REQUIRED)
find_package(rapidcheck REQUIRED)
include(GoogleTest)

# Property tests are sized by a case count: CLIPKIT_PROPERTY_CASES (default
# 2000 per property; CI may raise it) is passed to RapidCheck via RC_PARAMS.
set(CLIPKIT_PROPERTY_CASES 2000 CACHE STRING "RapidCheck cases per property")

file(GLOB CLIPKIT_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(clipkit_unit_tests ${CLIPKIT_UNIT_TESTS})
target_link_libraries(clipkit_unit_tests PRIVATE clipkit clipkit_oracle GTest::gtest_main)
clipkit_warnings(clipkit_unit_tests)
gtest_discover_tests(clipkit_unit_tests DISCOVERY_TIMEOUT 60)

# Polygon-clipping, raster-oracle and tessellation properties run an exact
# CGAL boolean operation, an arrangement or a constrained triangulation per case (about 100x a line case), so they get a
# tenth of the cases (CLIPKIT_POLYGON_PROPERTY_CASES, at least 100) in their own binary.
math(EXPR CLIPKIT_POLYGON_CASES_DEFAULT "${CLIPKIT_PROPERTY_CASES} / 10")
if(CLIPKIT_POLYGON_CASES_DEFAULT LESS 100)
  set(CLIPKIT_POLYGON_CASES_DEFAULT 100)
endif()
set(CLIPKIT_POLYGON_PROPERTY_CASES ${CLIPKIT_POLYGON_CASES_DEFAULT})
set(CLIPKIT_POLYGON_PROPERTY_SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/property/polygon_clip_properties.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/property/raster_oracle_properties.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/property/tess_properties.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/property/boolean_properties.cpp)
add_executable(clipkit_polygon_property_tests ${CLIPKIT_POLYGON_PROPERTY_SOURCES})
target_link_libraries(clipkit_polygon_property_tests PRIVATE clipkit clipkit_testing
                      clipkit_oracle GTest::gtest_main)
clipkit_warnings(clipkit_polygon_property_tests)
gtest_discover_tests(clipkit_polygon_property_tests DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT
    "RC_PARAMS=max_success=${CLIPKIT_POLYGON_PROPERTY_CASES} seed=20261214")

file(GLOB CLIPKIT_PROPERTY_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/property/*.cpp)
list(REMOVE_ITEM CLIPKIT_PROPERTY_TESTS ${CLIPKIT_POLYGON_PROPERTY_SOURCES})
if(CLIPKIT_PROPERTY_TESTS)
  add_executable(clipkit_property_tests ${CLIPKIT_PROPERTY_TESTS})
  target_link_libraries(clipkit_property_tests PRIVATE clipkit clipkit_testing clipkit_oracle
                        GTest::gtest_main)
  clipkit_warnings(clipkit_property_tests)
  gtest_discover_tests(clipkit_property_tests DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "RC_PARAMS=max_success=${CLIPKIT_PROPERTY_CASES} seed=20261214")
endif()

# Command-line contract tests (owned with apps/clipkit).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt AND TARGET clipkit_cli)
  add_subdirectory(cli)
endif()

# The C API, compiled as C99 against the shared library.
if(TARGET clipkit_c)
  add_executable(clipkit_c_api_test c/test_capi.c)
  set_target_properties(clipkit_c_api_test PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
                                                      C_EXTENSIONS OFF)
  target_compile_options(clipkit_c_api_test PRIVATE -Wall -Wextra -Wpedantic
                         $<$<BOOL:${CLIPKIT_WERROR}>:-Werror>)
  target_link_libraries(clipkit_c_api_test PRIVATE clipkit_c m)
  add_test(NAME c_api COMMAND clipkit_c_api_test)
endif()
if(TARGET clipkit_c)
  add_test(NAME c_api_exports COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/c/check_exports.sh
                                      $<TARGET_FILE:clipkit_c>)
endif()

# The Python module (python/): pytest + Hypothesis over the package as built
# (PYTHONPATH the build tree's python/), CLIPKIT_PROPERTY_CASES / 40 cases
# per Hypothesis property.
if(TARGET clipkit_python)
  math(EXPR CLIPKIT_PY_CASES "${CLIPKIT_PROPERTY_CASES} / 40")
  if(CLIPKIT_PY_CASES LESS 50)
    set(CLIPKIT_PY_CASES 50)
  endif()
  add_test(NAME python
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python PROPERTIES ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;CLIPKIT_PY_CASES=${CLIPKIT_PY_CASES};PYTHONDONTWRITEBYTECODE=1")
endif()
