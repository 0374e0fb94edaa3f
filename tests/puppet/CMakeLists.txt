ms_add_test(test_puppet
  SOURCES test_puppet_checks.cpp test_puppet_parsers.cpp test_puppet_mapping.cpp test_puppet_devices.cpp
  LIBS ms_puppet nlohmann_json::nlohmann_json LABELS unit)
add_test(NAME puppet_cli_e2e COMMAND bash ${PROJECT_SOURCE_DIR}/tests/e2e/puppet_cli.sh $<TARGET_FILE:motionsketch>)
set_tests_properties(puppet_cli_e2e PROPERTIES LABELS "e2e" TIMEOUT 300)
