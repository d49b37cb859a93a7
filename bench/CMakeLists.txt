# benchmarks
# rotlab_bench: rotlab's slerp, pow, product, vector rotation and quat→matrix beside
# GLM's and Eigen's, in double, over 64K fresh inputs; prints ns/op and rotlab/GLM at the end.
# Built with the project's build type (default RelWithDebInfo: -O2 -g -DNDEBUG).
find_package(benchmark REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
add_executable(rotlab_bench math_bench.cpp)
target_link_libraries(rotlab_bench
  PRIVATE rotlab_math glm::glm Eigen3::Eigen benchmark::benchmark rotlab_warnings)
if(ROTLAB_BUILD_TESTS)
  # Smoke test: every benchmark runs once, briefly, so the binary cannot rot.
  add_test(NAME bench.math_smoke
    COMMAND rotlab_bench --benchmark_repetitions=1 --benchmark_min_time=0.001 --paired_rounds=2)
  set_tests_properties(bench.math_smoke PROPERTIES LABELS bench TIMEOUT 30)
endif()

# rotlab_spline_bench: one spline evaluation and one motion sample (q, ω, ω') per scheme, over
# five keys.
add_executable(rotlab_spline_bench spline_bench.cpp)
target_link_libraries(rotlab_spline_bench PRIVATE rotlab_math rotlab_calc rotlab_files benchmark::benchmark rotlab_warnings)
if(ROTLAB_BUILD_TESTS)
  add_test(NAME bench.spline_smoke COMMAND rotlab_spline_bench --benchmark_min_time=0.001)
  set_tests_properties(bench.spline_smoke PROPERTIES LABELS bench TIMEOUT 30)
endif()

# ui_frame_bench: the full UI's frame time vs the bare ImGui demo window (run under xvfb-run).
if(ROTLAB_BUILD_GUI)
  add_executable(ui_frame_bench ui_frame_bench.cpp)
  target_link_libraries(ui_frame_bench PRIVATE rotlab_hosts rotlab_ui rotlab_files rotlab_warnings)
  find_program(ROTLAB_XVFB_RUN xvfb-run)
  if(ROTLAB_BUILD_TESTS AND ROTLAB_XVFB_RUN)
    # Smoke test: both cases render a few frames and print their figures (no timing asserted).
    add_test(NAME bench.ui_frame_smoke
      COMMAND ${ROTLAB_XVFB_RUN} -a -s "-screen 0 1600x900x24" $<TARGET_FILE:ui_frame_bench> 3)
    # The window tests' lock (tests/ui): two xvfb-run -a started together can race for a display.
    set_tests_properties(bench.ui_frame_smoke PROPERTIES LABELS bench TIMEOUT 60 RESOURCE_LOCK xvfb)
  endif()
endif()
