# Sketch retrieval (pivotal postures, trajectory filter) and histogram search
# live side by side here; sources are globbed so each can grow on its own.
file(GLOB MS_RETRIEVAL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(MS_RETRIEVAL_SOURCES)
  add_library(ms_retrieval STATIC ${MS_RETRIEVAL_SOURCES})
  # The sketch-retrieval SIMD kernel: no errno, no trapping math, so its loops vectorise.
  set_source_files_properties(posture_kernel.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math;-Wno-psabi")
  target_link_libraries(ms_retrieval PUBLIC ms_motion ms_sketch Threads::Threads)
  if(TARGET ms_recon)
    target_link_libraries(ms_retrieval PUBLIC ms_recon)
  endif()
endif()
