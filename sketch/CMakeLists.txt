add_library(ms_sketch STATIC document.cpp)
target_link_libraries(ms_sketch PUBLIC ms_motion PRIVATE nlohmann_json::nlohmann_json)
