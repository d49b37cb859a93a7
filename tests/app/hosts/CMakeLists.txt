# tests/app/hosts: what the GL hosts share (src/app/hosts).

# The GLFW hosts' input queue (glfw_input.h): when a held-back key release goes up.
add_executable(rotlab_glfw_input_tests glfw_input_test.cpp)
target_link_libraries(rotlab_glfw_input_tests PRIVATE rotlab_hosts GTest::gtest_main rotlab_warnings)
rotlab_gtests(rotlab_glfw_input_tests)

# The heap tuning the GL hosts apply. glibc's malloc only: ASan's allocator replaces it (and
# ignores mallopt), so the sanitizer build has nothing here to test.
if(NOT ROTLAB_SANITIZE)
  add_executable(rotlab_heap_tuning_tests heap_tuning_test.cpp)
  target_link_libraries(rotlab_heap_tuning_tests PRIVATE rotlab_hosts GTest::gtest_main rotlab_warnings)
  rotlab_gtests(rotlab_heap_tuning_tests)
endif()
