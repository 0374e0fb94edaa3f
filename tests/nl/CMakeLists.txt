ms_add_test(test_nl
  SOURCES test_scene.cpp test_understand.cpp test_temporal.cpp test_motion_search.cpp test_script.cpp
  LIBS ms_nl nlohmann_json::nlohmann_json LABELS unit)
target_include_directories(test_nl PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(test_nl PRIVATE MS_FUZZ_REGRESSIONS="${PROJECT_SOURCE_DIR}/tests/data/fuzz/regressions")
