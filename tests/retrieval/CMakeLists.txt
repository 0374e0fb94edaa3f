file(GLOB MS_RETRIEVAL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
if(MS_RETRIEVAL_TESTS AND TARGET ms_retrieval)
  ms_add_test(test_retrieval SOURCES ${MS_RETRIEVAL_TESTS} LIBS ms_retrieval ms_testsupport ms_fixtures nlohmann_json::nlohmann_json LABELS unit)
endif()
