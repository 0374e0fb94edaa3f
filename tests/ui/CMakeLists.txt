# Tests of the drawing application: the UI state and commands headless, the
# software renderer and EXR export, the pen valuator decoding, and end-to-end
# tests of the real window under Xvfb. (The sketch units it draws with, ink,
# undo, T-pose, labelling, are tests/sketch/test_sketch_*.cpp.)

if(TARGET ms_gui)
  file(GLOB MS_UI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_ui_*.cpp)
  ms_add_test(test_ui SOURCES ${MS_UI_TESTS} LIBS ms_gui ms_testsupport ms_fixtures LABELS unit)
  target_compile_definitions(test_ui PRIVATE MS_UI_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

  add_test(NAME gui_draw_e2e COMMAND bash ${PROJECT_SOURCE_DIR}/tests/e2e/gui_draw.sh $<TARGET_FILE:motionsketch>)
  add_test(NAME gui_screens_e2e COMMAND bash ${PROJECT_SOURCE_DIR}/tests/e2e/gui_screens.sh $<TARGET_FILE:motionsketch>
           ${MS_SHARED_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/data)
  add_test(NAME gui_redraw_e2e COMMAND bash ${PROJECT_SOURCE_DIR}/tests/e2e/gui_redraw.sh $<TARGET_FILE:motionsketch>
           ${MS_SHARED_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/data)
  add_test(NAME gui_script_e2e COMMAND bash ${PROJECT_SOURCE_DIR}/tests/e2e/gui_script.sh $<TARGET_FILE:motionsketch>
           ${MS_SHARED_DIR})
  add_test(NAME gui_unsaved_e2e COMMAND bash ${PROJECT_SOURCE_DIR}/tests/e2e/gui_unsaved.sh $<TARGET_FILE:motionsketch>
           ${CMAKE_CURRENT_SOURCE_DIR}/data)
  add_test(NAME gui_newuser_e2e COMMAND bash ${PROJECT_SOURCE_DIR}/tests/e2e/gui_newuser.sh $<TARGET_FILE:motionsketch>)
  add_test(NAME gui_messages_e2e COMMAND bash ${PROJECT_SOURCE_DIR}/tests/e2e/gui_messages.sh
           $<TARGET_FILE:motionsketch> ${CMAKE_CURRENT_SOURCE_DIR}/data)
  add_test(NAME gui_label_e2e COMMAND bash ${PROJECT_SOURCE_DIR}/tests/e2e/gui_label.sh $<TARGET_FILE:motionsketch>)
  add_test(NAME gui_suggest_all_e2e COMMAND bash ${PROJECT_SOURCE_DIR}/tests/e2e/gui_suggest_all.sh
           $<TARGET_FILE:motionsketch>)
  add_test(NAME gui_keys_e2e COMMAND bash ${PROJECT_SOURCE_DIR}/tests/e2e/gui_keys.sh $<TARGET_FILE:motionsketch>
           ${MS_SHARED_DIR})
  set_tests_properties(gui_keys_e2e PROPERTIES LABELS "e2e;gui" TIMEOUT 300 SKIP_RETURN_CODE 77)
  add_test(NAME gui_search_e2e COMMAND bash ${PROJECT_SOURCE_DIR}/tests/e2e/gui_search.sh $<TARGET_FILE:motionsketch>
           ${MS_SHARED_DIR})
  add_test(NAME gui_cancel_e2e COMMAND bash ${PROJECT_SOURCE_DIR}/tests/e2e/gui_cancel.sh $<TARGET_FILE:motionsketch>
           ${MS_SHARED_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/data)
  add_test(NAME gui_banner_e2e COMMAND bash ${PROJECT_SOURCE_DIR}/tests/e2e/gui_banner.sh $<TARGET_FILE:motionsketch>
           ${CMAKE_CURRENT_SOURCE_DIR}/data)
  add_test(NAME gui_fold_e2e COMMAND bash ${PROJECT_SOURCE_DIR}/tests/e2e/gui_fold.sh $<TARGET_FILE:motionsketch>
           ${CMAKE_CURRENT_SOURCE_DIR}/data)
  add_test(NAME gui_pick_e2e COMMAND bash ${PROJECT_SOURCE_DIR}/tests/e2e/gui_pick.sh $<TARGET_FILE:motionsketch>
           ${CMAKE_CURRENT_SOURCE_DIR}/data)
  add_test(NAME gui_sideon_e2e COMMAND bash ${PROJECT_SOURCE_DIR}/tests/e2e/gui_sideon.sh $<TARGET_FILE:motionsketch>
           ${CMAKE_CURRENT_SOURCE_DIR}/data)
  add_test(NAME gui_stepmsg_e2e COMMAND bash ${PROJECT_SOURCE_DIR}/tests/e2e/gui_stepmsg.sh $<TARGET_FILE:motionsketch>
           ${CMAKE_CURRENT_SOURCE_DIR}/data)
  add_test(NAME gui_stack_e2e COMMAND bash ${PROJECT_SOURCE_DIR}/tests/e2e/gui_stack.sh $<TARGET_FILE:motionsketch>
           ${CMAKE_CURRENT_SOURCE_DIR}/data)
  add_test(NAME gui_idlehint_e2e COMMAND bash ${PROJECT_SOURCE_DIR}/tests/e2e/gui_idlehint.sh
           $<TARGET_FILE:motionsketch>)
  add_test(NAME gui_tooltip_e2e COMMAND bash ${PROJECT_SOURCE_DIR}/tests/e2e/gui_tooltip.sh $<TARGET_FILE:motionsketch>
           ${CMAKE_CURRENT_SOURCE_DIR}/data)
  set_tests_properties(gui_draw_e2e gui_screens_e2e gui_redraw_e2e gui_script_e2e gui_unsaved_e2e gui_newuser_e2e
                       gui_messages_e2e gui_label_e2e gui_suggest_all_e2e gui_search_e2e gui_cancel_e2e gui_banner_e2e
                       gui_fold_e2e gui_pick_e2e gui_sideon_e2e gui_stepmsg_e2e gui_stack_e2e
                       gui_idlehint_e2e gui_tooltip_e2e PROPERTIES LABELS "e2e;gui" TIMEOUT 900 SKIP_RETURN_CODE 77)
endif()
