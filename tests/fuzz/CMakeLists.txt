# Fuzz targets, one reader each: LLVMFuzzerTestOneInput over what a user or another program may hand
# us. Built with clang and -DRHEOMAP_FUZZ=ON (scripts/fuzz), they link libFuzzer with ASan and UBSan
# and search; in every other build a small driver replays each file of the target's corpus
# (tests/fuzz/corpus/TARGET: the seeds and every input a search ever found), so ctest keeps them
# (in the fuzzing build, libFuzzer replays them itself: -runs=0).
function(rheomap_fuzz name)
  add_executable(fuzz_${name} ${name}_fuzz.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN})
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR})
  if(RHEOMAP_FUZZ)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    add_test(NAME Fuzz.${name}.CorpusReplays COMMAND fuzz_${name} -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  else()
    target_sources(fuzz_${name} PRIVATE replay_main.cpp)
    add_test(NAME Fuzz.${name}.CorpusReplays COMMAND fuzz_${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  endif()
endfunction()

rheomap_fuzz(scene rheomap_sim)
rheomap_fuzz(sweep rheomap_sweep)
rheomap_fuzz(summary rheomap_analysis)
rheomap_fuzz(run_file rheomap_sim)
rheomap_fuzz(sweep_table rheomap_sweep)
rheomap_fuzz(checkpoint rheomap_sim)
rheomap_fuzz(fill_cache rheomap_sim)
