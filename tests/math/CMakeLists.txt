# tests/math: the math core against the notes' claims, against GLM as an independent oracle,
# and (accuracy.py) against a 50-digit mpmath reference. Links only rotlab_math (+ GTest, GLM).
set(ROTLAB_MATH_TEST_SOURCES
  quat_test.cpp
  power_test.cpp
  rbt_test.cpp
  euler_test.cpp
  interpolation_test.cpp
  arcball_test.cpp
  spline_test.cpp
  finite_inputs_test.cpp
  long_drag_test.cpp
  code_snippet_test.cpp
  drag_style_test.cpp
  stereographic_test.cpp)
add_executable(rotlab_math_tests ${ROTLAB_MATH_TEST_SOURCES})
target_link_libraries(rotlab_math_tests PRIVATE rotlab_math glm::glm GTest::gtest_main rotlab_warnings)
rotlab_gtests(rotlab_math_tests COST 10 PROPERTIES LABELS math)

# accuracy_dump: rotlab's (and GLM's, and Eigen's if present) pow and slerp at 17 digits for
# scripts/accuracy.py, which checks them and the `rotlab calc` CLI against mpmath at 50 digits.
add_executable(rotlab_accuracy_dump accuracy_dump.cpp)
target_link_libraries(rotlab_accuracy_dump PRIVATE rotlab_math glm::glm rotlab_warnings)
find_package(Eigen3 3.3 QUIET NO_MODULE)
if(TARGET Eigen3::Eigen)
  target_link_libraries(rotlab_accuracy_dump PRIVATE Eigen3::Eigen)
  target_compile_definitions(rotlab_accuracy_dump PRIVATE ROTLAB_ACCURACY_WITH_EIGEN)
endif()

# The accuracy proof: worst angle and |norm − 1| per input class, limit 1e-15,
# through the CLI (6 runs per op, class and path: 144 processes, ~0.1 s each under ASan) and
# the dump (12,000 cases, GLM/Eigen beside). scripts/test.sh runs it on the optimized build,
# the binary users get (label accuracy).
add_test(NAME math.accuracy
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/accuracy.py --cli-cases 6 --dump-cases 500
          --rotlab $<TARGET_FILE:rotlab> --dump $<TARGET_FILE:rotlab_accuracy_dump>)
set_tests_properties(math.accuracy PROPERTIES LABELS "math;accuracy" TIMEOUT 300 COST 40)
