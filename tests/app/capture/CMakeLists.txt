# tests/app/capture: `rotlab capture` (src/app/capture) run as a user runs it, under OSMesa
# (no display): its outputs, its bad input, the pixels the math predicts, the golden pictures,
# the demos; animation/ holds the animated formats' tests.

# rotlab_capture_test(TARGET SOURCES...): a test binary that runs the built `rotlab`.
function(rotlab_capture_test target)
  add_executable(${target} ${ARGN})
  target_link_libraries(${target}
    PRIVATE rotlab_files rotlab_render rotlab_test_support GTest::gtest_main rotlab_warnings)
  target_compile_definitions(${target} PRIVATE ROTLAB_BINARY="$<TARGET_FILE:rotlab>")
  add_dependencies(${target} rotlab)
endfunction()

# Outputs, determinism, and every bad input; the files and text capture is given.
rotlab_capture_test(rotlab_capture_cli_tests capture_cli_test.cpp capture_files_test.cpp)
rotlab_gtests(rotlab_capture_cli_tests COST 65 PROPERTIES ENVIRONMENT "${ROTLAB_OSMESA_TEST_ENV}")

# Outputs (symlink, device, FIFO, stdout, all or nothing), limits, the state at load. A FIFO
# test blocks on its reader if capture exits before opening the FIFO: bounded, so a
# regression fails in two minutes instead of hanging the suite.
rotlab_capture_test(rotlab_capture_outputs_tests capture_outputs_test.cpp)
rotlab_gtests(rotlab_capture_outputs_tests COST 25 PROPERTIES ENVIRONMENT "${ROTLAB_OSMESA_TEST_ENV}"
  TIMEOUT 120)

# The full frame: pixels the math predicts.
rotlab_capture_test(rotlab_frame_pixel_tests frame_pixels_test.cpp)
rotlab_gtests(rotlab_frame_pixel_tests COST 8 PROPERTIES ENVIRONMENT "${ROTLAB_OSMESA_TEST_ENV}")

# Golden PNGs (tests/golden/; regenerate with tests/golden/regenerate.sh BUILD_DIR).
rotlab_capture_test(rotlab_golden_tests golden_test.cpp)
target_compile_definitions(rotlab_golden_tests PRIVATE ROTLAB_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden")
rotlab_gtests(rotlab_golden_tests COST 7 PROPERTIES ENVIRONMENT "${ROTLAB_OSMESA_TEST_ENV}")

# `rotlab capture --demo` and `rotlab --list-demos`: every demo renders with its card.
rotlab_capture_test(rotlab_demo_capture_tests demo_capture_test.cpp)
rotlab_gtests(rotlab_demo_capture_tests COST 20 PROPERTIES ENVIRONMENT "${ROTLAB_OSMESA_TEST_ENV}")

add_subdirectory(animation)
