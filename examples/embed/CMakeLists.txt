# A program that uses an installed clipkit:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<clipkit prefix> && cmake --build build
cmake_minimum_required(VERSION 3.25)
project(clipkit_embed LANGUAGES CXX)

find_package(clipkit REQUIRED)

add_executable(embed main.cpp)
target_link_libraries(embed PRIVATE clipkit::clipkit)
target_compile_options(embed PRIVATE -Wall -Wextra -Wpedantic)
