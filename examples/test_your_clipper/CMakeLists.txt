# Testing your own clipper with clipkit's public testing tools, against an
# installed clipkit:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<clipkit prefix> && cmake --build build
#   ctest --test-dir build          (RC_PARAMS=max_success=N for more cases)
# With clang, also builds the libFuzzer harness fuzz_my_clipper.
cmake_minimum_required(VERSION 3.25)
project(test_your_clipper LANGUAGES CXX)

find_package(clipkit REQUIRED)
find_package(GTest REQUIRED)
find_package(rapidcheck REQUIRED)
enable_testing()

add_executable(property_test property_test.cpp)
target_link_libraries(property_test PRIVATE clipkit::testing clipkit::oracle GTest::gtest_main)
target_compile_options(property_test PRIVATE -Wall -Wextra -Wpedantic)
add_test(NAME property_test COMMAND property_test)

if(CMAKE_CXX_COMPILER_ID MATCHES Clang)
  add_executable(fuzz_my_clipper fuzz_my_clipper.cpp)
  target_link_libraries(fuzz_my_clipper PRIVATE clipkit::clipkit clipkit::oracle)
  target_compile_options(fuzz_my_clipper PRIVATE -Wall -Wextra -Wpedantic
                         -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_my_clipper PRIVATE -fsanitize=fuzzer,address,undefined)
endif()
