# libFuzzer targets (clang only): scripts/fuzz.sh builds and runs them.
add_executable(fuzz_bvh fuzz_bvh.cpp)
target_link_libraries(fuzz_bvh PRIVATE ms_motion)
add_executable(fuzz_sketch fuzz_sketch.cpp)
target_link_libraries(fuzz_sketch PRIVATE ms_sketch)
foreach(t fuzz_bvh fuzz_sketch)
  target_compile_options(${t} PRIVATE -fsanitize=fuzzer)
  target_link_options(${t} PRIVATE -fsanitize=fuzzer)
endforeach()
