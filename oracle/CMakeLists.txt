# The CGAL-backed oracle: the only code in clipkit that includes CGAL. Its
# translation units compile once and everything else links the result.
find_package(CGAL REQUIRED)
add_library(clipkit_oracle src/line_oracle.cpp)
add_library(clipkit::oracle ALIAS clipkit_oracle)
target_include_directories(clipkit_oracle PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(clipkit_oracle PUBLIC clipkit PRIVATE CGAL::CGAL)
clipkit_warnings(clipkit_oracle)
set_target_properties(clipkit_oracle PROPERTIES POSITION_INDEPENDENT_CODE ON)
