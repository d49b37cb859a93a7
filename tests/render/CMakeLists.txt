# tests/render: the render layer's tests and capture's. Everything runs under OSMesa (no display).

# Every test runs without DISPLAY (runProcess in run_rotlab.h also strips it from what the
# tests spawn). Under -DROTLAB_SANITIZE=ON, LeakSanitizer ignores Mesa's own leaks
# (tests/lsan-osmesa.supp) and keeps quiet about it. One variable only: rotlab_gtests
# (gtest_discover_tests) splits a list of them into separate properties.
if(ROTLAB_SANITIZE)
  set(ROTLAB_RENDER_TEST_ENV
    "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan-osmesa.supp:print_suppressions=0")
else()
  set(ROTLAB_RENDER_TEST_ENV "DISPLAY=")
endif()

# Pure CPU parts of the render layer: geometry, images, PNG.
add_executable(rotlab_render_unit_tests geometry_test.cpp image_test.cpp)
target_link_libraries(rotlab_render_unit_tests PRIVATE rotlab_render GTest::gtest_main rotlab_warnings)
rotlab_gtests(rotlab_render_unit_tests)

# SceneRenderer drawing into an OSMesa buffer.
add_executable(rotlab_render_scene_tests scene_test.cpp)
target_link_libraries(rotlab_render_scene_tests
  PRIVATE rotlab_hosts rotlab_files rotlab_render GTest::gtest_main rotlab_warnings)
rotlab_gtests(rotlab_render_scene_tests COST 9 PROPERTIES ENVIRONMENT "${ROTLAB_RENDER_TEST_ENV}")

# `rotlab capture` run as a process: outputs, determinism, bad input.
add_executable(rotlab_capture_cli_tests capture_cli_test.cpp capture_files_test.cpp)
target_link_libraries(rotlab_capture_cli_tests
  PRIVATE rotlab_hosts rotlab_files rotlab_render GTest::gtest_main rotlab_warnings)
target_compile_definitions(rotlab_capture_cli_tests PRIVATE
  ROTLAB_BINARY="$<TARGET_FILE:rotlab>")
add_dependencies(rotlab_capture_cli_tests rotlab)
rotlab_gtests(rotlab_capture_cli_tests COST 65 PROPERTIES ENVIRONMENT "${ROTLAB_RENDER_TEST_ENV}")

# Hostile input through capture: outputs (symlink, device, FIFO, stdout, all or nothing), limits,
# state at load.
add_executable(rotlab_capture_outputs_tests capture_outputs_test.cpp)
target_link_libraries(rotlab_capture_outputs_tests
  PRIVATE rotlab_hosts rotlab_files rotlab_render GTest::gtest_main rotlab_warnings)
target_compile_definitions(rotlab_capture_outputs_tests PRIVATE
  ROTLAB_BINARY="$<TARGET_FILE:rotlab>")
add_dependencies(rotlab_capture_outputs_tests rotlab)
# A FIFO test blocks on its reader if capture exits before opening the FIFO: bounded, so a
# regression fails in two minutes instead of hanging the suite.
rotlab_gtests(rotlab_capture_outputs_tests COST 25 PROPERTIES ENVIRONMENT "${ROTLAB_RENDER_TEST_ENV}"
 TIMEOUT 120)

# The full frame through `rotlab capture`: pixels the math predicts.
add_executable(rotlab_frame_pixel_tests frame_pixels_test.cpp)
target_link_libraries(rotlab_frame_pixel_tests
  PRIVATE rotlab_calc rotlab_files rotlab_sandbox rotlab_render GTest::gtest_main rotlab_warnings)
target_compile_definitions(rotlab_frame_pixel_tests PRIVATE ROTLAB_BINARY="$<TARGET_FILE:rotlab>")
add_dependencies(rotlab_frame_pixel_tests rotlab)
rotlab_gtests(rotlab_frame_pixel_tests COST 8 PROPERTIES ENVIRONMENT "${ROTLAB_RENDER_TEST_ENV}")

# Golden PNGs (tests/golden/; regenerate with tests/golden/regenerate.sh BUILD_DIR).
add_executable(rotlab_golden_tests golden_test.cpp)
target_link_libraries(rotlab_golden_tests PRIVATE rotlab_render GTest::gtest_main rotlab_warnings)
target_compile_definitions(rotlab_golden_tests PRIVATE
  ROTLAB_BINARY="$<TARGET_FILE:rotlab>" ROTLAB_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden")
add_dependencies(rotlab_golden_tests rotlab)
rotlab_gtests(rotlab_golden_tests COST 7 PROPERTIES ENVIRONMENT "${ROTLAB_RENDER_TEST_ENV}")

# Capture vs the window under Xvfb (xvfb-run, xdotool: Debian packages xvfb, xauth, xdotool).
add_executable(rotlab_window_parity_tests window_parity_test.cpp)
target_link_libraries(rotlab_window_parity_tests
  PRIVATE rotlab_calc rotlab_files rotlab_render GTest::gtest_main rotlab_warnings)
target_compile_definitions(rotlab_window_parity_tests PRIVATE ROTLAB_BINARY="$<TARGET_FILE:rotlab>")
add_dependencies(rotlab_window_parity_tests rotlab)
rotlab_gtests(rotlab_window_parity_tests COST 8 PROPERTIES ENVIRONMENT "${ROTLAB_RENDER_TEST_ENV}" RUN_SERIAL TRUE)

# Animated outputs read back with Pillow (python3-pil), ImageMagick and ffprobe (scripts/
# install-deps.sh installs all three): frames against the PNG sequence, durations, loops,
# determinism, bad input. One ctest per unittest method, named by the property it checks.
set(ROTLAB_ANIMATION_TEST /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/capture_animation_test.py
  $<TARGET_FILE:rotlab>)
foreach(case
    Animation.test_webp_frames_equal_the_png_sequence_exactly
    Animation.test_gif_frames_equal_the_png_sequence_within_the_stated_error
    Animation.test_gif_has_one_global_palette_and_no_local_ones
    Animation.test_gif_loop_count_is_what_was_asked
    Animation.test_fps_sets_the_stored_duration_as_each_format_rounds_it
    Animation.test_webp_played_out_is_the_sequence_even_when_frames_repeat
    Animation.test_a_still_stretch_longer_than_a_webp_frame_plays_its_whole_time
    Animation.test_same_command_gives_byte_identical_files
    Animation.test_imagemagick_identify_reads_the_frames
    Animation.test_mp4_has_the_frames_and_rate_asked
    BadInput.test_every_bad_animation_option_is_one_line_exit_2_and_no_file
    BadInput.test_unwritable_path
    BadInput.test_gif_beyond_its_memory_maximum_is_refused_before_rendering
    BadInput.test_mp4_without_ffmpeg_names_it
    BadInput.test_mp4_onto_a_full_disk_is_rotlabs_one_line_naming_the_path
    BadInput.test_a_failing_or_vanishing_ffmpeg_is_one_line_and_no_file
    )
  string(REGEX REPLACE "\\.test_" "." name "${case}")
  add_test(NAME capture_animation.${name} COMMAND ${ROTLAB_ANIMATION_TEST} ${case})
  set_tests_properties(capture_animation.${name} PROPERTIES ENVIRONMENT "${ROTLAB_RENDER_TEST_ENV}")
endforeach()

# `rotlab capture --demo` and `rotlab --list-demos`: every demo renders with its card.
add_executable(rotlab_demo_capture_tests demo_capture_test.cpp)
target_link_libraries(rotlab_demo_capture_tests
  PRIVATE rotlab_files rotlab_render GTest::gtest_main rotlab_warnings)
target_compile_definitions(rotlab_demo_capture_tests PRIVATE ROTLAB_BINARY="$<TARGET_FILE:rotlab>")
add_dependencies(rotlab_demo_capture_tests rotlab)
rotlab_gtests(rotlab_demo_capture_tests COST 20 PROPERTIES ENVIRONMENT "${ROTLAB_RENDER_TEST_ENV}")
