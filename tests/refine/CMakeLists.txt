# The cost functor tests include refine/detail (Ceres) directly.
find_package(Ceres REQUIRED)
file(GLOB MS_REFINE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
ms_add_test(test_refine SOURCES ${MS_REFINE_TESTS} LIBS ms_refine ms_testsupport ms_fixtures Ceres::ceres nlohmann_json::nlohmann_json LABELS unit)
# The CLI test runs the real executable.
add_dependencies(test_refine motionsketch)
