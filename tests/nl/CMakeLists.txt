ms_add_test(test_nl
  SOURCES test_scene.cpp test_understand.cpp test_temporal.cpp test_motion_search.cpp test_script.cpp
  LIBS ms_nl nlohmann_json::nlohmann_json LABELS unit)
