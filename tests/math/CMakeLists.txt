# tests/math: the math core against the notes' claims, against GLM as an independent oracle,
# and (accuracy.py) against a 50-digit mpmath reference. Links only rotlab_math (+ GTest, GLM).
set(ROTLAB_MATH_TEST_SOURCES
  quat_test.cpp
  power_test.cpp
  rbt_test.cpp
  euler_test.cpp
  interpolation_test.cpp
  arcball_test.cpp)
add_executable(rotlab_math_tests ${ROTLAB_MATH_TEST_SOURCES})
target_link_libraries(rotlab_math_tests PRIVATE rotlab_math glm::glm GTest::gtest_main rotlab_warnings)
gtest_discover_tests(rotlab_math_tests PROPERTIES LABELS math)
