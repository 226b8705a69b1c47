# libFuzzer harnesses: one executable per fuzz/*.cpp, linked with
# -fsanitize=fuzzer (clang only). The fuzz preset compiles every translation
# unit with -fsanitize=fuzzer-no-link,address,undefined; the harnesses add the
# sanitizers themselves too, so a plain clang configure with
# -DCLIPKIT_BUILD_FUZZ=ON also works. Run: build/fuzz/fuzz/<name> fuzz/corpus/<name>
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "CLIPKIT_BUILD_FUZZ needs clang (libFuzzer); fuzz harnesses are not built "
                  "with ${CMAKE_CXX_COMPILER_ID}")
  return()
endif()
if(NOT TARGET clipkit_oracle)
  message(FATAL_ERROR "the fuzz harnesses need the oracle (CLIPKIT_BUILD_ORACLE=ON)")
endif()

set(CLIPKIT_FUZZ_SANITIZERS "-fsanitize=fuzzer,address,undefined")
file(GLOB CLIPKIT_FUZZ_HARNESSES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source ${CLIPKIT_FUZZ_HARNESSES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE clipkit clipkit_oracle)
  target_compile_options(${name} PRIVATE ${CLIPKIT_FUZZ_SANITIZERS})
  target_link_options(${name} PRIVATE ${CLIPKIT_FUZZ_SANITIZERS})
  clipkit_warnings(${name})
endforeach()
