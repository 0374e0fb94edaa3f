# Benchmarks print JSON and are never part of the test run's pass/fail.
# Each bench_<name>.cpp is one program; it links every module there is.
file(GLOB MS_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${MS_BENCHES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE ms_motion ms_sketch nlohmann_json::nlohmann_json Threads::Threads)
  foreach(m ms_recon ms_retrieval ms_refine ms_puppet ms_nl ms_testsupport)
    if(TARGET ${m})
      target_link_libraries(${name} PRIVATE ${m})
    endif()
  endforeach()
  target_compile_definitions(${name} PRIVATE MS_SHARED_DIR="${MS_SHARED_DIR}")
endforeach()
