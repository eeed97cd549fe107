add_executable(mesh_a_file mesh_a_file.cpp)
target_link_libraries(mesh_a_file PRIVATE mixquad::mixquad)
