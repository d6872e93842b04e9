# The first program of docs/architecture.md, built against an installed selfmodel:
#   cmake -S docs/examples -B build-example -DCMAKE_PREFIX_PATH=<install prefix> && cmake --build build-example
cmake_minimum_required(VERSION 3.22)
project(selfmodel_first_program LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(selfmodel CONFIG REQUIRED)
add_executable(first_program first_program.cpp)
target_link_libraries(first_program PRIVATE selfmodel::selfmodel)
