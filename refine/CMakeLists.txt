# Sketch-based refinement (paper 001, section 5). Ceres and Eigen appear only
# in .cpp files and in refine/detail/ (internal headers, not public API).
find_package(Ceres REQUIRED)
file(GLOB MS_REFINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/detail/*.cpp)
# The spline solve's block factorisation also in an AVX2 + FMA build, taken
# at run time where the processor has both (detail/band_kernels.h). Only that
# one file gets the flags.
set(MS_AVX2_SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/detail/band_kernels_avx2.cpp)
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag("-mavx2 -mfma" MS_COMPILER_HAS_AVX2)
if(MS_COMPILER_HAS_AVX2 AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  set_source_files_properties(${MS_AVX2_SOURCE} PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma" SKIP_UNITY_BUILD_INCLUSION ON)
  set(MS_AVX2_BAND_KERNELS 1)
else()
  list(REMOVE_ITEM MS_REFINE_SOURCES ${MS_AVX2_SOURCE})
  set(MS_AVX2_BAND_KERNELS 0)
endif()
add_library(ms_refine STATIC ${MS_REFINE_SOURCES})
target_compile_definitions(ms_refine PRIVATE MS_AVX2_BAND_KERNELS=${MS_AVX2_BAND_KERNELS})
target_link_libraries(ms_refine PUBLIC ms_motion ms_sketch ms_recon PRIVATE Ceres::ceres)
target_include_directories(ms_refine PUBLIC ${PROJECT_SOURCE_DIR})
