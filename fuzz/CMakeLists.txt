# Fuzz targets: one per reader and one for the whole pipeline.
# - With -DMIXQUAD_FUZZ=ON and CXX=clang++: libFuzzer executables fuzz_TARGET (scripts/fuzz.sh
#   configures, builds and runs them).
# - In the test build: fuzz_replay_TARGET, the same target with a plain main that replays the
#   committed corpus fuzz/corpus/TARGET/ and the slow regression inputs fuzz/slow/TARGET/ (kept
#   out of the libFuzzer seeds: seconds each under the sanitizers) as a CTest test
#   (fuzz_corpus_TARGET).
function(mixquad_fuzz_target name source)
  if(MIXQUAD_FUZZ)
    add_executable(fuzz_${name} ${source})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    set(target fuzz_${name})
  else()
    add_executable(fuzz_replay_${name} ${source} replay_main.cpp)
    set(folders ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/slow/${name})
      list(APPEND folders ${CMAKE_CURRENT_SOURCE_DIR}/slow/${name})
    endif()
    add_test(NAME fuzz_corpus_${name} COMMAND fuzz_replay_${name} ${folders})
    set(target fuzz_replay_${name})
  endif()
  target_link_libraries(${target} PRIVATE mixquad)
  if(ARGN)
    target_compile_definitions(${target} PRIVATE ${ARGN})
  endif()
endfunction()

foreach(ext poly mdl off geojson wkt reg oct txt)
  mixquad_fuzz_target(${ext} fuzz_reader.cpp MIXQUAD_FUZZ_EXTENSION="${ext}")
endforeach()
mixquad_fuzz_target(pipeline fuzz_pipeline.cpp)
