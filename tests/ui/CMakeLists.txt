# tests/ui: the Dear ImGui half (src/ui): the frame in process, its panels and captions, and
# the window under Xvfb (window_test.py), aimed with the sandbox's own layout (ui_layout_probe).

# ui::Frame in process under OSMesa: what the frame lays out fits (no clipped panel).
add_executable(rotlab_ui_frame_tests frame_fit_test.cpp)
target_link_libraries(rotlab_ui_frame_tests PRIVATE rotlab_hosts rotlab_ui rotlab_files GTest::gtest_main rotlab_warnings)
rotlab_gtests(rotlab_ui_frame_tests COST 150 PROPERTIES ENVIRONMENT "${ROTLAB_OSMESA_TEST_ENV}")

# Pasting a state: the panels' pasteState over the app's state codec, in-process (a Dear
# ImGui context for the clipboard; no GL).
add_executable(rotlab_paste_state_tests paste_state_test.cpp)
target_link_libraries(rotlab_paste_state_tests
  PRIVATE rotlab_ui rotlab_calc rotlab_files GTest::gtest_main rotlab_warnings)
rotlab_gtests(rotlab_paste_state_tests)

# The layout and arcball circles the window uses, as JSON, for the window tests to aim with.
add_executable(ui_layout_probe layout_probe.cpp)
target_link_libraries(ui_layout_probe PRIVATE rotlab_sandbox rotlab_calc rotlab_files rotlab_warnings)

# docs/arcball-drag.input's comment names the circle the drag aims at: it is the window's.
add_test(NAME ui_docs_drag_input_names_the_windows_circle
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs_input_comment_test.py
          $<TARGET_FILE:ui_layout_probe> ${PROJECT_SOURCE_DIR}/docs/arcball-drag.input)

# The window under Xvfb (real X input through xdotool), driven by window_test.py. They share
# one lock: two xvfb-run -a started together can race for a display number.
set(ROTLAB_XVFB xvfb-run -a -s "-screen 0 1600x900x24")
set(ROTLAB_WINDOW_TEST /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/window_test.py)
set(ROTLAB_WINDOW_WORK ${CMAKE_CURRENT_BINARY_DIR}/window_test)
add_test(NAME ui_window_screenshot_shows_three_panes
  COMMAND ${ROTLAB_XVFB} ${ROTLAB_WINDOW_TEST} screenshot $<TARGET_FILE:rotlab>
          $<TARGET_FILE:ui_layout_probe> ${ROTLAB_WINDOW_WORK})
add_test(NAME ui_window_xdotool_drag_turns_key_by_arcball_rotation
  COMMAND ${ROTLAB_XVFB} ${ROTLAB_WINDOW_TEST} drag $<TARGET_FILE:rotlab>
          $<TARGET_FILE:ui_layout_probe> ${ROTLAB_WINDOW_WORK})
# A 200 % screen: its own server, big enough for the 3200x1800 window, that keeps the resource
# database (Xft.dpi) between clients (-noreset).
add_test(NAME ui_window_at_200_percent_has_the_same_logical_layout_and_drag
  COMMAND xvfb-run -a -s "-screen 0 3400x2000x24 -noreset" ${ROTLAB_WINDOW_TEST} hidpi $<TARGET_FILE:rotlab>
          $<TARGET_FILE:ui_layout_probe> ${ROTLAB_WINDOW_WORK}/hidpi)
add_test(NAME ui_window_shift_drag_is_constrained_to_the_eye_axis
  COMMAND ${ROTLAB_XVFB} ${ROTLAB_WINDOW_TEST} shiftdrag $<TARGET_FILE:rotlab>
          $<TARGET_FILE:ui_layout_probe> ${ROTLAB_WINDOW_WORK})
add_test(NAME ui_window_shortcuts_and_clipboard_copy_paste
  COMMAND ${ROTLAB_XVFB} ${ROTLAB_WINDOW_TEST} keys $<TARGET_FILE:rotlab> ${ROTLAB_WINDOW_WORK})
add_test(NAME ui_window_double_click_in_a_pane_frames_the_keys
  COMMAND ${ROTLAB_XVFB} ${ROTLAB_WINDOW_TEST} doubleclick $<TARGET_FILE:rotlab> ${ROTLAB_WINDOW_WORK})
add_test(NAME ui_window_twelve_font_changes_keep_every_panel_drawn
  COMMAND ${ROTLAB_XVFB} ${ROTLAB_WINDOW_TEST} fontkeys $<TARGET_FILE:rotlab>
          $<TARGET_FILE:ui_layout_probe> ${ROTLAB_WINDOW_WORK})
add_test(NAME ui_window_bad_state_exits_2_before_opening
  COMMAND ${ROTLAB_XVFB} ${ROTLAB_WINDOW_TEST} badstate $<TARGET_FILE:rotlab> ${ROTLAB_WINDOW_WORK})
add_test(NAME ui_window_failed_state_out_replaces_no_screenshot
  COMMAND ${ROTLAB_XVFB} ${ROTLAB_WINDOW_TEST} allornothing $<TARGET_FILE:rotlab> ${ROTLAB_WINDOW_WORK})
add_test(NAME ui_window_every_demo_opens_with_its_card_and_the_loaders_state
  COMMAND ${ROTLAB_XVFB} ${ROTLAB_WINDOW_TEST} demos $<TARGET_FILE:rotlab>
          $<TARGET_FILE:ui_layout_probe> ${ROTLAB_WINDOW_WORK})
add_test(NAME ui_window_arrow_and_page_keys_step_through_the_demos
  COMMAND ${ROTLAB_XVFB} ${ROTLAB_WINDOW_TEST} demokeys $<TARGET_FILE:rotlab>
          $<TARGET_FILE:ui_layout_probe> ${ROTLAB_WINDOW_WORK})
add_test(NAME ui_window_no_display_exits_1_suggesting_capture
  COMMAND ${ROTLAB_WINDOW_TEST} nodisplay $<TARGET_FILE:rotlab> ${ROTLAB_WINDOW_WORK})
# COST (here, on math.accuracy and rotlab_gtests' binaries): with no timings from an earlier run (a fresh
# clone, CI) ctest starts the costliest tests first, so these windows, which run one at a
# time, do not end the run alone on one core.
set_tests_properties(
  ui_window_screenshot_shows_three_panes ui_window_xdotool_drag_turns_key_by_arcball_rotation
  ui_window_shift_drag_is_constrained_to_the_eye_axis
  ui_window_at_200_percent_has_the_same_logical_layout_and_drag
  ui_window_shortcuts_and_clipboard_copy_paste ui_window_bad_state_exits_2_before_opening
  ui_window_double_click_in_a_pane_frames_the_keys
  ui_window_twelve_font_changes_keep_every_panel_drawn
  ui_window_failed_state_out_replaces_no_screenshot
  ui_window_every_demo_opens_with_its_card_and_the_loaders_state
  ui_window_arrow_and_page_keys_step_through_the_demos
  PROPERTIES RESOURCE_LOCK xvfb TIMEOUT 120 COST 20)
# Ten windows, one per demo: a few seconds each on a loaded machine.
# scripts/test.sh runs it on the optimized build (label demo-sweep): under the sanitizers it was
# 20 to 40 s of CI's budget, and capture --demo (tests/app/capture) takes each demo through the
# same loader and frame there.
set_tests_properties(ui_window_every_demo_opens_with_its_card_and_the_loaders_state
  PROPERTIES TIMEOUT 300 COST 60 LABELS demo-sweep)

# Under -DROTLAB_SANITIZE=ON, LeakSanitizer finds 255 strdup'd strings (5323 bytes) that Mesa's
# GLX driver leaks at exit from a module it has already unloaded, so no suppression can name
# it. A bare GLFW program that only opens a GL 3.3 window and closes it leaks exactly the same;
# ASan and UBSan stay on for these tests, only the leak check at exit is off.
if(ROTLAB_SANITIZE)
  set_tests_properties(
    ui_window_screenshot_shows_three_panes ui_window_xdotool_drag_turns_key_by_arcball_rotation
    ui_window_shift_drag_is_constrained_to_the_eye_axis
    ui_window_at_200_percent_has_the_same_logical_layout_and_drag
    ui_window_shortcuts_and_clipboard_copy_paste
    ui_window_double_click_in_a_pane_frames_the_keys
    ui_window_twelve_font_changes_keep_every_panel_drawn
    ui_window_failed_state_out_replaces_no_screenshot
    ui_window_every_demo_opens_with_its_card_and_the_loaders_state
    ui_window_arrow_and_page_keys_step_through_the_demos
    PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
endif()

# ui::drawCaptions on Dear ImGui's draw list (CPU only: a font atlas, no GL).
add_executable(rotlab_ui_caption_tests caption_test.cpp)
target_link_libraries(rotlab_ui_caption_tests PRIVATE rotlab_ui GTest::gtest_main rotlab_warnings)
rotlab_gtests(rotlab_ui_caption_tests)
