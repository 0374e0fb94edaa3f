# The command-line families (cli_*.cpp) register themselves at start-up, so
# the CLI is an object library: every family is linked into the executable.
file(GLOB MS_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli_*.cpp)
add_library(ms_cli OBJECT ${MS_CLI_SOURCES} progress.cpp)
target_link_libraries(ms_cli PUBLIC ms_motion ms_sketch CLI11::CLI11 nlohmann_json::nlohmann_json)
foreach(m ms_recon ms_retrieval ms_refine ms_puppet ms_nl)
  if(TARGET ${m})
    target_link_libraries(ms_cli PUBLIC ${m})
  endif()
endforeach()

if(MS_BUILD_GUI AND TARGET ms_gui)
  add_executable(motionsketch main.cpp)
  target_link_libraries(motionsketch PRIVATE ms_cli ms_gui)
else()
  add_executable(motionsketch main.cpp gui_unavailable.cpp)
  target_link_libraries(motionsketch PRIVATE ms_cli)
endif()
