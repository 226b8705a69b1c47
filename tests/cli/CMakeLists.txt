# Command-line contract tests: each script runs the built clipkit binary and
# checks exact stdout, stderr prefixes and exit statuses.
find_program(CLIPKIT_BASH bash REQUIRED)
foreach(name clip_textbook clip_formats clip_polygon clip_polygons clip_homogeneous raster errors help
             render demo tessellate boolean hardening hardening_resources)
  add_test(NAME cli.${name}
           COMMAND ${CLIPKIT_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.sh
                   $<TARGET_FILE:clipkit_cli>)
  set_tests_properties(cli.${name} PROPERTIES LABELS cli TIMEOUT 120)
endforeach()

# The WKT reader and writer behind the CLI formats (src/io/wkt.cpp).
add_executable(clipkit_cli_wkt_test wkt_test.cpp)
target_link_libraries(clipkit_cli_wkt_test PRIVATE clipkit GTest::gtest_main)
clipkit_warnings(clipkit_cli_wkt_test)
add_test(NAME cli.wkt COMMAND clipkit_cli_wkt_test)
set_tests_properties(cli.wkt PROPERTIES LABELS cli)
