add_library(ms_sketch STATIC document.cpp ink.cpp edit_history.cpp tpose_figure.cpp joint_suggestion.cpp saved_motion.cpp figure_reading.cpp)
target_link_libraries(ms_sketch PUBLIC ms_motion PRIVATE nlohmann_json::nlohmann_json)
