find_package(benchmark REQUIRED)
add_executable(mixquad_bench bench_pipeline.cpp)
target_link_libraries(mixquad_bench PRIVATE mixquad benchmark::benchmark)
target_compile_definitions(mixquad_bench PRIVATE MIXQUAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
