# tests/app/window: the window (src/app/window) against capture. The window's own behaviour
# under Xvfb is tests/ui/window_test.py's.

# Capture vs the window under Xvfb (xvfb-run, xdotool: Debian packages xvfb, xauth, xdotool):
# the same pixels, the same state after the same drag.
add_executable(rotlab_window_parity_tests window_parity_test.cpp)
target_link_libraries(rotlab_window_parity_tests
  PRIVATE rotlab_calc rotlab_files rotlab_render rotlab_test_support GTest::gtest_main rotlab_warnings)
target_compile_definitions(rotlab_window_parity_tests PRIVATE ROTLAB_BINARY="$<TARGET_FILE:rotlab>")
add_dependencies(rotlab_window_parity_tests rotlab)
rotlab_gtests(rotlab_window_parity_tests COST 8 PROPERTIES ENVIRONMENT "${ROTLAB_OSMESA_TEST_ENV}" RUN_SERIAL TRUE)
