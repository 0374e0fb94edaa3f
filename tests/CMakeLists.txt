find_package(GTest REQUIRED)
find_package(TinyGLTF REQUIRED)  # test_gltf_write reads files back with its loader
include(GoogleTest)

# One test binary per module; tests mirror the source tree.
function(ms_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    MS_SHARED_DIR="${MS_SHARED_DIR}" MS_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    MS_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "${T_LABELS}" TIMEOUT 300)
endfunction()

ms_add_test(test_motion
  SOURCES motion/test_math.cpp motion/test_bvh.cpp motion/test_clip_ops.cpp motion/test_joint_roles.cpp
          motion/test_library.cpp motion/test_gltf_write.cpp motion/test_mirror.cpp motion/test_key_poses.cpp motion/test_key_edit.cpp
          motion/test_library_reliability.cpp motion/test_file_io.cpp motion/test_bvh_limits_layout.cpp
          motion/test_fixtures.cpp
  LIBS ms_motion ms_fixtures nlohmann_json::nlohmann_json TinyGLTF::TinyGLTF SQLite::SQLite3 LABELS unit)
# The library stores, the same cases on an SQLite file and on a PostgreSQL
# server: a throwaway cluster (tests/e2e/pg_cluster.sh) started by a fixture;
# without a server installed the server cases skip with the reason.
set(MS_PG_DIR ${PROJECT_BINARY_DIR}/tests/pg_cluster)
add_test(NAME pg_cluster_start COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e/pg_cluster.sh start ${MS_PG_DIR})
set_tests_properties(pg_cluster_start PROPERTIES FIXTURES_SETUP pg_cluster LABELS "pg" TIMEOUT 120)
add_test(NAME pg_cluster_stop COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e/pg_cluster.sh stop ${MS_PG_DIR})
set_tests_properties(pg_cluster_stop PROPERTIES FIXTURES_CLEANUP pg_cluster LABELS "pg" TIMEOUT 120)
add_executable(test_library_stores motion/test_library_stores.cpp)
target_link_libraries(test_library_stores PRIVATE ms_motion ms_fixtures GTest::gtest GTest::gtest_main)
target_compile_definitions(test_library_stores PRIVATE MS_SHARED_DIR="${MS_SHARED_DIR}")
gtest_discover_tests(test_library_stores DISCOVERY_MODE PRE_TEST PROPERTIES LABELS unit TIMEOUT 300
                     FIXTURES_REQUIRED pg_cluster ENVIRONMENT "MS_PG_DIR=${MS_PG_DIR}")

ms_add_test(test_sketch SOURCES sketch/test_document.cpp sketch/test_saved_motion.cpp sketch/test_saved_keys.cpp sketch/test_document_limits.cpp LIBS ms_sketch nlohmann_json::nlohmann_json LABELS unit)

# The pen's side of sketch/: ink, undo, T-pose, labelling, facing, joint snapping, strokes over lines
# (test_sketch_*.cpp; their sketch files are the GUI tests' ones, tests/ui/data).
file(GLOB MS_SKETCH_INK_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sketch/test_sketch_*.cpp)
ms_add_test(test_sketch_ink SOURCES ${MS_SKETCH_INK_TESTS} LIBS ms_sketch ms_motion ms_fixtures LABELS unit)
target_compile_definitions(test_sketch_ink PRIVATE MS_UI_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/ui/data")

foreach(sub recon retrieval refine puppet nl ui)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt")
    add_subdirectory(${sub})
  endif()
endforeach()

# End-to-end tests of the real executable (shell scripts).
add_test(NAME cli_e2e COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e/cli.sh $<TARGET_FILE:motionsketch> ${MS_SHARED_DIR}
         ${CMAKE_CURRENT_SOURCE_DIR}/data)
set_tests_properties(cli_e2e PROPERTIES LABELS "e2e" TIMEOUT 600 SKIP_RETURN_CODE 77)
# kill -9 during imports: the library stays whole and a last import completes it.
add_test(NAME import_kill_e2e COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e/import_kill.sh $<TARGET_FILE:motionsketch>
         ${MS_SHARED_DIR} 6)
set_tests_properties(import_kill_e2e PROPERTIES LABELS "e2e" TIMEOUT 600 SKIP_RETURN_CODE 77)
# The command line on a PostgreSQL library: the 174 clips, the same rankings as a file library, two imports
# at once, a reader role, a stopped server (its own second cluster). Skips (77) without a server or data.
add_test(NAME pg_cli_e2e COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e/pg_cli.sh $<TARGET_FILE:motionsketch> ${MS_SHARED_DIR}
         ${CMAKE_CURRENT_SOURCE_DIR})
if(TARGET ms_gui)
  # The GUI with an unreachable server library: the error posted, the drawing kept.
  add_test(NAME gui_pg_e2e COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e/gui_pg.sh $<TARGET_FILE:motionsketch>)
  set_tests_properties(gui_pg_e2e PROPERTIES LABELS "e2e;gui;pg" TIMEOUT 300 SKIP_RETURN_CODE 77)
endif()
set_tests_properties(pg_cli_e2e PROPERTIES LABELS "e2e;pg" TIMEOUT 600 SKIP_RETURN_CODE 77
                     FIXTURES_REQUIRED pg_cluster ENVIRONMENT "MS_PG_DIR=${MS_PG_DIR}")
