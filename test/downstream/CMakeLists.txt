# A downstream project, as a user writes it: finds the installed package and partitions the
# bundled part on a Surface_mesh and on a Polyhedron_3 (run by test/test_install.sh).
cmake_minimum_required(VERSION 3.16)
project(Surface_partitioning_downstream LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(Surface_partitioning 0.1 REQUIRED)
add_executable(downstream downstream.cpp)
target_link_libraries(downstream PRIVATE CGAL::Surface_partitioning)
