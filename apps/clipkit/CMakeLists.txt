# The clipkit command-line tool. The demo verb needs the CGAL-backed oracle;
# without it the tool still builds and `clipkit demo` reports that it is missing.
add_executable(clipkit_cli main.cpp cli.cpp cmd_clip.cpp cmd_clip_homogeneous.cpp cmd_raster.cpp
                           cmd_render.cpp cmd_tessellate.cpp cmd_boolean.cpp)
set_target_properties(clipkit_cli PROPERTIES OUTPUT_NAME clipkit)
target_link_libraries(clipkit_cli PRIVATE clipkit)
target_compile_definitions(clipkit_cli PRIVATE CLIPKIT_VERSION="${PROJECT_VERSION}")
clipkit_warnings(clipkit_cli)
if(TARGET clipkit_oracle)
  target_sources(clipkit_cli PRIVATE
    cmd_demo.cpp
    cases.cpp
    line_agreement.cpp
    report.cpp
    report_line_clipping.cpp
    polygon_agreement.cpp
    report_polygon_clipping.cpp
    report_bitmap.cpp
    report_raster.cpp
    report_pipeline.cpp
    report_tessellation.cpp
    report_boolean.cpp)
  target_link_libraries(clipkit_cli PRIVATE clipkit_oracle)
  target_compile_definitions(clipkit_cli PRIVATE CLIPKIT_HAVE_ORACLE=1)
endif()
install(TARGETS clipkit_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
