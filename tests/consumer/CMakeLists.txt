# A tiny external project, built against an installed selfmodel exactly as a user would.
cmake_minimum_required(VERSION 3.22)
project(selfmodel_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(selfmodel CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE selfmodel::selfmodel)
target_compile_definitions(consumer PRIVATE SELFMODEL_DATA_DIR="${SELFMODEL_DATA_DIR}")
