# tests/render: owned by the render work. Everything runs under OSMesa (no display).

# Every test runs without DISPLAY (runProcess in run_rotlab.h also strips it from what the
# tests spawn). Under -DROTLAB_SANITIZE=ON, LeakSanitizer ignores Mesa's own leaks
# (tests/lsan-osmesa.supp) and keeps quiet about it. One variable only: gtest_discover_tests
# splits a list of them into separate properties.
if(ROTLAB_SANITIZE)
  set(ROTLAB_RENDER_TEST_ENV
    "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan-osmesa.supp:print_suppressions=0")
else()
  set(ROTLAB_RENDER_TEST_ENV "DISPLAY=")
endif()

# Pure CPU parts of the render layer: geometry, images, PNG.
add_executable(rotlab_render_unit_tests geometry_test.cpp image_test.cpp)
target_link_libraries(rotlab_render_unit_tests PRIVATE rotlab_render GTest::gtest_main rotlab_warnings)
gtest_discover_tests(rotlab_render_unit_tests)

# SceneRenderer drawing into an OSMesa buffer.
add_executable(rotlab_render_scene_tests scene_test.cpp)
target_link_libraries(rotlab_render_scene_tests
  PRIVATE rotlab_hosts rotlab_render GTest::gtest_main rotlab_warnings)
gtest_discover_tests(rotlab_render_scene_tests PROPERTIES ENVIRONMENT "${ROTLAB_RENDER_TEST_ENV}")

# `rotlab capture` run as a process: outputs, determinism, bad input.
add_executable(rotlab_capture_cli_tests capture_cli_test.cpp)
target_link_libraries(rotlab_capture_cli_tests
  PRIVATE rotlab_hosts rotlab_render GTest::gtest_main rotlab_warnings)
target_compile_definitions(rotlab_capture_cli_tests PRIVATE
  ROTLAB_BINARY="$<TARGET_FILE:rotlab>")
add_dependencies(rotlab_capture_cli_tests rotlab)
gtest_discover_tests(rotlab_capture_cli_tests PROPERTIES ENVIRONMENT "${ROTLAB_RENDER_TEST_ENV}")

# The full frame through `rotlab capture`: pixels the math predicts.
add_executable(rotlab_frame_pixel_tests frame_pixels_test.cpp)
target_link_libraries(rotlab_frame_pixel_tests
  PRIVATE rotlab_app_core rotlab_ui_core rotlab_render GTest::gtest_main rotlab_warnings)
target_compile_definitions(rotlab_frame_pixel_tests PRIVATE ROTLAB_BINARY="$<TARGET_FILE:rotlab>")
add_dependencies(rotlab_frame_pixel_tests rotlab)
gtest_discover_tests(rotlab_frame_pixel_tests PROPERTIES ENVIRONMENT "${ROTLAB_RENDER_TEST_ENV}")

# Golden PNGs (tests/golden/; regenerate with tests/golden/regenerate.sh BUILD_DIR).
add_executable(rotlab_golden_tests golden_test.cpp)
target_link_libraries(rotlab_golden_tests PRIVATE rotlab_render GTest::gtest_main rotlab_warnings)
target_compile_definitions(rotlab_golden_tests PRIVATE
  ROTLAB_BINARY="$<TARGET_FILE:rotlab>" ROTLAB_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden")
add_dependencies(rotlab_golden_tests rotlab)
gtest_discover_tests(rotlab_golden_tests PROPERTIES ENVIRONMENT "${ROTLAB_RENDER_TEST_ENV}")

# Capture vs the window under Xvfb (xvfb-run, xdotool: Debian packages xvfb, xauth, xdotool).
add_executable(rotlab_window_parity_tests window_parity_test.cpp)
target_link_libraries(rotlab_window_parity_tests
  PRIVATE rotlab_app_core rotlab_render GTest::gtest_main rotlab_warnings)
target_compile_definitions(rotlab_window_parity_tests PRIVATE ROTLAB_BINARY="$<TARGET_FILE:rotlab>")
add_dependencies(rotlab_window_parity_tests rotlab)
gtest_discover_tests(rotlab_window_parity_tests PROPERTIES ENVIRONMENT "${ROTLAB_RENDER_TEST_ENV}" RUN_SERIAL TRUE)

# `rotlab capture --demo` and `rotlab --list-demos`: every demo renders with its card.
add_executable(rotlab_demo_capture_tests demo_capture_test.cpp)
target_link_libraries(rotlab_demo_capture_tests
  PRIVATE rotlab_demos rotlab_render GTest::gtest_main rotlab_warnings)
target_compile_definitions(rotlab_demo_capture_tests PRIVATE ROTLAB_BINARY="$<TARGET_FILE:rotlab>")
add_dependencies(rotlab_demo_capture_tests rotlab)
gtest_discover_tests(rotlab_demo_capture_tests PROPERTIES ENVIRONMENT "${ROTLAB_RENDER_TEST_ENV}")
