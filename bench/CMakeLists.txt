# Benchmarks print JSON and are never part of the test run's pass/fail.
add_executable(bench_import bench_import.cpp)
target_link_libraries(bench_import PRIVATE ms_motion nlohmann_json::nlohmann_json)
target_compile_definitions(bench_import PRIVATE MS_SHARED_DIR="${MS_SHARED_DIR}")
