# libFuzzer targets (clang only): one per reader and one for the whole pipeline.
# Configure with CXX=clang++ and -DMIXQUAD_FUZZ=ON; scripts/fuzz.sh does it and runs them.
foreach(ext poly mdl off reg oct txt)
  add_executable(fuzz_${ext} fuzz_reader.cpp)
  target_compile_definitions(fuzz_${ext} PRIVATE MIXQUAD_FUZZ_EXTENSION="${ext}")
  target_link_libraries(fuzz_${ext} PRIVATE mixquad)
  target_link_options(fuzz_${ext} PRIVATE -fsanitize=fuzzer)
endforeach()
add_executable(fuzz_pipeline fuzz_pipeline.cpp)
target_link_libraries(fuzz_pipeline PRIVATE mixquad)
target_link_options(fuzz_pipeline PRIVATE -fsanitize=fuzzer)
