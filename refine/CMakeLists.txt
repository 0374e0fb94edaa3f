# Sketch-based refinement (paper 001, section 5). Ceres and Eigen appear only
# in .cpp files and in refine/detail/ (internal headers, not public API).
find_package(Ceres REQUIRED)
file(GLOB MS_REFINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/detail/*.cpp)
add_library(ms_refine STATIC ${MS_REFINE_SOURCES})
target_link_libraries(ms_refine PUBLIC ms_motion ms_sketch ms_recon PRIVATE ms_retrieval Ceres::ceres)
target_include_directories(ms_refine PUBLIC ${PROJECT_SOURCE_DIR})
