cmake_minimum_required(VERSION 3.16)
project(mixquad VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MIXQUAD_BUILD_TESTS "Build the GoogleTest suite" ON)
option(MIXQUAD_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(MIXQUAD_BUILD_EXAMPLES "Build the API example" ON)

option(MIXQUAD_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(MIXQUAD_SANITIZE)
  # Every undefined behaviour is an error, not a message to scroll past.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

option(MIXQUAD_FUZZ "Build the libFuzzer targets in fuzz/ (clang; implies the sanitizers)" OFF)
if(MIXQUAD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MIXQUAD_FUZZ needs clang (CXX=clang++): libFuzzer is part of clang")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

# CGAL 5.5 is header-only; keep its warnings out of ours.
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL 5.5 REQUIRED)
find_package(Boost REQUIRED COMPONENTS program_options)
find_package(OpenMP)
find_package(nlohmann_json 3.2 REQUIRED)

include(GNUInstallDirs)

# The library. CGAL types stay inside src/geometry/: everything else sees the abstract
# Geometry interface, so only the kernel translation units pay CGAL's compile time.
add_library(mixquad
  src/io/input_error.cpp
  src/io/text_lines.cpp
  src/io/poly_reader.cpp
  src/io/mdl_reader.cpp
  src/io/off_reader.cpp
  src/io/rings.cpp
  src/io/geojson_reader.cpp
  src/io/wkt_reader.cpp
  src/io/read_input.cpp
  src/io/refinement_files.cpp
  src/io/atomic_file.cpp
  src/io/output_file.cpp
  src/io/vtk_writer.cpp
  src/io/svg_writer.cpp
  src/io/mesh_writer.cpp
  src/io/gmsh_writer.cpp
  src/io/off_writer.cpp
  src/io/m3d_writer.cpp
  src/io/mvm_writer.cpp
  src/io/getfem_writer.cpp
  src/io/medit_writer.cpp
  src/quality/quality.cpp
  src/geometry/geometry.cpp
  src/geometry/verifying_geometry.cpp
  src/geometry/geometry_epick.cpp
  src/geometry/geometry_epeck.cpp
  src/geometry/geometry_fast.cpp
  src/quadtree/quadtree.cpp
  src/quadtree/subdivide.cpp
  src/refine/refine.cpp
  src/refine/level_requests.cpp
  src/balance/balance.cpp
  src/conform/transition_patterns.cpp
  src/conform/conform.cpp
  src/boundary/core_cells.cpp
  src/boundary/chords.cpp
  src/boundary/band_graph.cpp
  src/boundary/boundary_fit.cpp
  src/allquad/quad_split.cpp
  src/boundary/recombine.cpp
  src/smooth/smooth.cpp
  src/geometry/constrained_triangulation.cpp
  src/geometry/constrained_triangulation_epick.cpp
  src/geometry/constrained_triangulation_epeck.cpp
  src/mesh/mesh_check.cpp
  src/mesh/mesh_edges.cpp
  src/mesh/domain_check.cpp
  src/mesh/quality_floors.cpp
  src/pipeline/domain.cpp
  src/pipeline/limits.cpp
  src/pipeline/pipeline.cpp
  src/pipeline/report_json.cpp
)
add_library(mixquad::mixquad ALIAS mixquad)
target_include_directories(mixquad
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(mixquad PRIVATE CGAL::CGAL nlohmann_json::nlohmann_json)
if(OpenMP_CXX_FOUND)
  target_link_libraries(mixquad PRIVATE OpenMP::OpenMP_CXX)
endif()
target_compile_options(mixquad PRIVATE -Wall -Wextra)
set_target_properties(mixquad PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The command line's options, shared by the CLI and the Python module (one set of names).
add_library(mixquad_cli_options STATIC src/cli/options_parser.cpp)
target_include_directories(mixquad_cli_options PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(mixquad_cli_options PUBLIC mixquad Boost::program_options)
target_compile_options(mixquad_cli_options PRIVATE -Wall -Wextra)
set_target_properties(mixquad_cli_options PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(mixquad_cli src/cli/main.cpp)
set_target_properties(mixquad_cli PROPERTIES OUTPUT_NAME mixquad)
find_package(Threads REQUIRED)
target_link_libraries(mixquad_cli PRIVATE mixquad_cli_options Threads::Threads)
target_compile_options(mixquad_cli PRIVATE -Wall -Wextra)

# The Python module (import mixquad), built for the system interpreter where pybind11 is found.
# It lands in BUILD/python/ and installs into that interpreter's dist-packages under the prefix.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG QUIET)
# Not in the sanitized builds: the interpreter would have to preload the sanitizer runtime.
if(pybind11_FOUND AND NOT MIXQUAD_SANITIZE AND NOT MIXQUAD_FUZZ)
  set(python_default ON)
else()
  set(python_default OFF)
endif()
option(MIXQUAD_PYTHON "Build the Python module (needs pybind11-dev and python3-dev)" ${python_default})
if(MIXQUAD_PYTHON)
  if(NOT pybind11_FOUND)
    message(FATAL_ERROR "MIXQUAD_PYTHON needs pybind11 (apt-get install pybind11-dev python3-dev)")
  endif()
  pybind11_add_module(mixquad_python MODULE src/python/module.cpp)
  set_target_properties(mixquad_python PROPERTIES OUTPUT_NAME mixquad
                        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
  target_link_libraries(mixquad_python PRIVATE mixquad_cli_options)
  target_compile_options(mixquad_python PRIVATE -Wall -Wextra)
  if(NOT DEFINED MIXQUAD_PYTHON_INSTALL_DIR)
    # Debian's interpreter looks in PREFIX/lib/python3.X/dist-packages (for /usr/local).
    execute_process(COMMAND ${Python_EXECUTABLE} -c
      "import os, sys, sysconfig; p = sysconfig.get_path('platlib'); b = next((b for b in ('/usr/local', sys.prefix) if p.startswith(b + '/')), None); print(os.path.relpath(p, b) if b else p)"
      OUTPUT_VARIABLE MIXQUAD_PYTHON_INSTALL_DIR OUTPUT_STRIP_TRAILING_WHITESPACE)
  endif()
  install(TARGETS mixquad_python LIBRARY DESTINATION ${MIXQUAD_PYTHON_INSTALL_DIR})
endif()

# Installation and find_package(mixquad) support.
install(TARGETS mixquad EXPORT mixquadTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS mixquad_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/mixquad DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
include(CMakePackageConfigHelpers)
install(EXPORT mixquadTargets NAMESPACE mixquad:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mixquad)
configure_package_config_file(cmake/mixquadConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/mixquadConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mixquad)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/mixquadConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/mixquadConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/mixquadConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mixquad)

if(MIXQUAD_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(MIXQUAD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MIXQUAD_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(MIXQUAD_FUZZ OR MIXQUAD_BUILD_TESTS)
  add_subdirectory(fuzz)
endif()
