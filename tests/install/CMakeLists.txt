# A separate project that finds an installed mixquad, as a user's project would.
cmake_minimum_required(VERSION 3.16)
project(uses_mixquad CXX)
find_package(mixquad REQUIRED)
add_executable(mesh_a_file ${MIXQUAD_EXAMPLE})
target_link_libraries(mesh_a_file PRIVATE mixquad::mixquad)
