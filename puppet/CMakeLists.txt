# Glove puppeteering (paper section 3): device parsers and backends, mapping
# tables, the puppet / marionette / walk solvers, takes. No GL or ImGui here.
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet)
pkg_check_modules(HIDAPI REQUIRED IMPORTED_TARGET hidapi-hidraw)
pkg_check_modules(LIBUSB REQUIRED IMPORTED_TARGET libusb-1.0)

add_library(ms_puppet STATIC
  body_model.cpp mapping_table.cpp glove_report.cpp tracker_record.cpp replay.cpp
  puppet_engine.cpp walk.cpp marionette_bullet.cpp puppet_skeleton.cpp take.cpp
  session.cpp device.cpp device_hid.cpp device_usb.cpp profile_json.cpp puppet_pose.cpp table_editor.cpp
  demo_pairs.cpp calibration_store.cpp gesture.cpp live_input.cpp)
target_include_directories(ms_puppet PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(ms_puppet PRIVATE MS_PUPPET_SHARED_DIR="${MS_SHARED_DIR}")
target_link_libraries(ms_puppet PUBLIC ms_motion Threads::Threads
  PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json PkgConfig::BULLET PkgConfig::HIDAPI PkgConfig::LIBUSB)
