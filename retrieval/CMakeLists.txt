# Sketch retrieval (pivotal postures, trajectory filter) and histogram search
# live side by side here; sources are globbed so each can grow on its own.
file(GLOB MS_RETRIEVAL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(MS_RETRIEVAL_SOURCES)
  add_library(ms_retrieval STATIC ${MS_RETRIEVAL_SOURCES})
  target_link_libraries(ms_retrieval PUBLIC ms_motion ms_sketch Threads::Threads)
  if(TARGET ms_recon)
    target_link_libraries(ms_retrieval PUBLIC ms_recon)
  endif()
endif()
