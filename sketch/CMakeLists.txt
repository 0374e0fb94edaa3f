add_library(ms_sketch STATIC document.cpp ink.cpp edit_history.cpp tpose_figure.cpp joint_suggestion.cpp saved_motion.cpp saved_keys.cpp figure_reading.cpp stroke_labelling.cpp reading_score.cpp stroke_contacts.cpp stroke_head.cpp limb_fit.cpp facing.cpp outlined_torso.cpp)
find_package(OpenCV REQUIRED COMPONENTS core imgproc ximgproc)
target_link_libraries(ms_sketch PUBLIC ms_motion PRIVATE nlohmann_json::nlohmann_json ${OpenCV_LIBS})
target_include_directories(ms_sketch SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
# Pen-stroke geometry the label tool and the redraw edit use (moved from ui/, issue 24).
target_sources(ms_sketch PRIVATE joint_snap.cpp stroke_edit.cpp)
target_sources(ms_sketch PRIVATE layout_reading.cpp)  # the closing figure drawn beside the first (issue 22)
