# A program using gaittune as an installed library: cmake -S examples/table2 -B b -DCMAKE_PREFIX_PATH=<prefix>
cmake_minimum_required(VERSION 3.22)
project(gaittune_table2 LANGUAGES CXX)

find_package(gaittune 1.0 REQUIRED)
add_executable(table2 main.cpp)
target_link_libraries(table2 PRIVATE gaittune::dynamics)  # brings C++20, Eigen, urdfdom, assimp
