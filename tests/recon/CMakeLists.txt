file(GLOB MS_RECON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
if(MS_RECON_TESTS)
  ms_add_test(test_recon SOURCES ${MS_RECON_TESTS} LIBS ms_recon LABELS unit)
endif()
