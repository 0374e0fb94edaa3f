ms_add_test(test_puppet
  SOURCES test_puppet_checks.cpp test_puppet_parsers.cpp test_puppet_mapping.cpp test_puppet_devices.cpp
  LIBS ms_puppet nlohmann_json::nlohmann_json LABELS unit)
