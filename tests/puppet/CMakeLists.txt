ms_add_test(test_puppet
  SOURCES test_puppet_checks.cpp test_puppet_parsers.cpp test_puppet_mapping.cpp test_puppet_devices.cpp
    test_puppet_editor.cpp test_puppet_gesture.cpp test_puppet_live_input.cpp
    test_puppet_limits.cpp
  LIBS ms_puppet nlohmann_json::nlohmann_json LABELS unit)
target_compile_definitions(test_puppet PRIVATE MS_PUPPET_FUZZ_DIR="${PROJECT_SOURCE_DIR}/tests/data/fuzz")
add_test(NAME puppet_cli_e2e COMMAND bash ${PROJECT_SOURCE_DIR}/tests/e2e/puppet_cli.sh $<TARGET_FILE:motionsketch>)
set_tests_properties(puppet_cli_e2e PROPERTIES LABELS "e2e" TIMEOUT 300)
if(MS_BUILD_GUI)
  add_test(NAME gui_glove_e2e COMMAND bash ${PROJECT_SOURCE_DIR}/tests/e2e/gui_glove.sh $<TARGET_FILE:motionsketch> ${MS_SHARED_DIR})
  set_tests_properties(gui_glove_e2e PROPERTIES LABELS "e2e;gui" TIMEOUT 300 SKIP_RETURN_CODE 77)
endif()
