# tests/app/web: the page's touch gestures (touch_gestures.h), natively: which mouse actions a
# finger makes, and in which frame each is due. The page itself is tested in headless
# Chromium by tests/web.
add_executable(rotlab_touch_tests touch_gestures_test.cpp)
target_link_libraries(rotlab_touch_tests PRIVATE rotlab_touch GTest::gtest_main rotlab_warnings)
rotlab_gtests(rotlab_touch_tests)
