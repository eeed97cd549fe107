find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(mixquad_tests
  io/test_readers.cpp
  io/test_geo_readers.cpp
  io/test_writers.cpp
  quality/test_quality.cpp
  quadtree/test_quadtree.cpp
  conform/test_transition_patterns.cpp
  balance/test_balance.cpp
  geometry/test_geometry.cpp
  pipeline/test_pipeline.cpp
  boundary/test_guarantee_matrix.cpp
  boundary/test_band_parts.cpp
  boundary/test_regions.cpp
  boundary/test_junctions.cpp
  refine/test_refinement_modes.cpp
  property/test_random_domains.cpp
  robustness/test_robustness.cpp
  robustness/test_predicate_families.cpp
  mesh/test_mesh_check.cpp
  mesh/test_mesh_edges.cpp
)
target_include_directories(mixquad_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(mixquad_tests PRIVATE mixquad GTest::gtest GTest::gtest_main)
target_compile_definitions(mixquad_tests PRIVATE MIXQUAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(mixquad_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# The command line against every bad input (exit 2, one line naming the file, no output) and
# every corpus file (exit 0, a conforming mesh judged by the independent checker where python
# with numpy is present).
find_program(SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
add_test(NAME cli_end_to_end
  COMMAND ${CMAKE_COMMAND} -E env MIXQUAD_BIN=$<TARGET_FILE:mixquad_cli>
          bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/end_to_end.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_end_to_end PROPERTIES TIMEOUT 1200)

# The guarantee matrix judged by the independent meshcheck.py (validity and quality floors),
# where /usr/bin/python3 with numpy and ../shared are present (skipped otherwise). Three of the
# matrix's option sets keep it to a few minutes (cli_end_to_end judges -s 2 and -a 1 -s 5 with
# meshcheck.py already); the script without options runs all.
add_test(NAME meshcheck_guarantee_matrix
  COMMAND ${CMAKE_COMMAND} -E env MIXQUAD_BIN=$<TARGET_FILE:mixquad_cli>
          bash ${CMAKE_CURRENT_SOURCE_DIR}/boundary/meshcheck_matrix.sh ${PROJECT_SOURCE_DIR}
          "-s 4" "-s 8" "-a 4 -s 8")
set_tests_properties(meshcheck_guarantee_matrix PROPERTIES TIMEOUT 1500 SKIP_RETURN_CODE 77)

# Each region of each multi-region input (data/regions) judged by meshcheck.py on its own: the
# region's cells against the region's part of the domain, found from the loops and seeds
# independently of mixquad (skipped without ../shared, shapely or meshio).
add_test(NAME regions_meshcheck
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/regions/check_regions.py $<TARGET_FILE:mixquad_cli>
          ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/../shared)
set_tests_properties(regions_meshcheck PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77)

# Every output format through its external readers (meshio, Gmsh, where installed), every
# refinement mode and re-meshing from the command line, and the bad refinement inputs.
add_test(NAME cli_formats_and_modes
  COMMAND ${CMAKE_COMMAND} -E env MIXQUAD_BIN=$<TARGET_FILE:mixquad_cli>
          bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/formats_and_modes.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_formats_and_modes PROPERTIES TIMEOUT 600)

# One and two threads write the same bytes with every writer.
add_test(NAME cli_thread_determinism
  COMMAND ${CMAKE_COMMAND} -E env MIXQUAD_BIN=$<TARGET_FILE:mixquad_cli>
          bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/thread_determinism.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_thread_determinism PROPERTIES TIMEOUT 600)

# find_package(mixquad) from another project, against an installed copy; with the Python
# module, its installed copy imports and meshes too.
if(MIXQUAD_PYTHON)
  set(installed_python ${Python_EXECUTABLE} ${MIXQUAD_PYTHON_INSTALL_DIR})
endif()
add_test(NAME install_find_package
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/find_package_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
          ${installed_python})
set_tests_properties(install_find_package PROPERTIES TIMEOUT 300)

# The stress campaign's regression inputs (tests/stress/regressions/MANIFEST), and a seeded
# campaign of 60 new cases over every family (tests/stress/families.py), judged by the library
# checker and, where ../shared is present, meshcheck.py; quality floors are reported, validity
# must hold.
add_test(NAME stress_regressions
  COMMAND ${CMAKE_COMMAND} -E env MIXQUAD_BIN=$<TARGET_FILE:mixquad_cli>
          bash ${CMAKE_CURRENT_SOURCE_DIR}/stress/replay.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(stress_regressions PROPERTIES TIMEOUT 600)
if(SYSTEM_PYTHON3)
  add_test(NAME stress_campaign
    COMMAND ${SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/stress/run_stress.py $<TARGET_FILE:mixquad_cli>
            --cases 60 --seed 7 --jobs 1 --validity-only --timeout 120)
  set_tests_properties(stress_campaign PROPERTIES TIMEOUT 1200)
endif()

# The include graph of src/ points one way (core, io and quality, geometry, quadtree, mesh,
# refine, balance, conform, boundary, smooth, pipeline, cli): tests/layers/check_layers.py.
find_program(ANY_PYTHON3 python3)
if(ANY_PYTHON3)
  add_test(NAME include_layers COMMAND ${ANY_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_layers.py ${PROJECT_SOURCE_DIR})
endif()

# The Python module (pytest): the same meshes and errors as the command line, meshio read-back.
if(MIXQUAD_PYTHON)
  add_test(NAME python_module
    COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_BINARY_DIR}/python MIXQUAD_BIN=$<TARGET_FILE:mixquad_cli>
            ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python_module PROPERTIES TIMEOUT 600)
endif()
