# Animation from natural-language scripts (paper 002): Link Grammar parsing,
# WordNet lemmas, query frames, temporal constraints, the motion-frame
# database, search (eq. 1), scheduling with automatic motions, synthesis.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LINKGRAMMAR REQUIRED IMPORTED_TARGET link-grammar)
find_library(WORDNET_LIBRARY NAMES wordnet REQUIRED)
find_path(WORDNET_INCLUDE_DIR wn.h REQUIRED)
file(GLOB MS_NL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(ms_nl STATIC ${MS_NL_SOURCES})
target_include_directories(ms_nl PRIVATE ${WORDNET_INCLUDE_DIR})
target_link_libraries(ms_nl PUBLIC ms_motion nlohmann_json::nlohmann_json
                      PRIVATE PkgConfig::LINKGRAMMAR ${WORDNET_LIBRARY} SQLite::SQLite3 Threads::Threads)
