find_package(benchmark REQUIRED)
# Throughput and peak heap per element.
add_executable(mixquad_bench bench_pipeline.cpp)
target_link_libraries(mixquad_bench PRIVATE mixquad benchmark::benchmark)
target_compile_definitions(mixquad_bench PRIVATE MIXQUAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Per-stage times per geometry kernel (the classification case uses the internal quadtree API).
add_executable(mixquad_bench_stages bench_stages.cpp)
target_link_libraries(mixquad_bench_stages PRIVATE mixquad benchmark::benchmark)
target_include_directories(mixquad_bench_stages PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(mixquad_bench_stages PRIVATE MIXQUAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Writer throughput in MB/s, every format, ASCII and binary.
add_executable(mixquad_bench_writers bench_writers.cpp)
target_link_libraries(mixquad_bench_writers PRIVATE mixquad benchmark::benchmark)
target_compile_definitions(mixquad_bench_writers PRIVATE MIXQUAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
