# Test and benchmark support, never linked into the program: sketches made
# by projecting library motion (with an artist's noise) and a pen's wobble.
add_library(ms_testsupport STATIC synthetic_sketch.cpp refine_sketch.cpp pen_wobble.cpp)
target_include_directories(ms_testsupport PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ms_testsupport PUBLIC ms_motion ms_sketch ms_recon ms_retrieval ms_refine)
# Small clips of our own (a procedural walk, run, wave, bow and kick) for the
# tests that check logic rather than behaviour on real performances.
add_library(ms_fixtures STATIC fixture_clips.cpp)
target_include_directories(ms_fixtures PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ms_fixtures PUBLIC ms_motion)
