# tests/sandbox: the sandbox's pure half (src/sandbox), no GL and no Dear ImGui: the layout,
# input, the panes' view models, the keys as a timeline, polylines, text wrapping, the demo
# library's stepping and the inspector's formulas.
add_executable(rotlab_sandbox_tests layout_test.cpp input_test.cpp pane_view_test.cpp
  euler_view_test.cpp drag_style_input_test.cpp demo_library_test.cpp keyframes_test.cpp
  polyline_test.cpp text_wrap_test.cpp s3_view_test.cpp key_curves_test.cpp)
target_link_libraries(rotlab_sandbox_tests PRIVATE rotlab_sandbox GTest::gtest_main rotlab_warnings)
rotlab_gtests(rotlab_sandbox_tests COST 8)

# The numbers the sandbox shows against the built `rotlab calc` on the same inputs: the
# inspector's Formulas, the key editor's quaternion, the drag's lift, the quaternion pane's plots.
add_executable(rotlab_sandbox_calc_tests formulas_test.cpp pane_calc_test.cpp)
target_link_libraries(rotlab_sandbox_calc_tests
  PRIVATE rotlab_sandbox rotlab_test_support nlohmann_json::nlohmann_json GTest::gtest_main
          rotlab_warnings)
target_compile_definitions(rotlab_sandbox_calc_tests PRIVATE ROTLAB_BINARY="$<TARGET_FILE:rotlab>")
add_dependencies(rotlab_sandbox_calc_tests rotlab)
rotlab_gtests(rotlab_sandbox_calc_tests)
