# rotlab_test_support: what the tests share. The one process runner (run_process.h: how a test
# runs the built binaries), a fresh folder per test (temp_folder.h), the message of a
# UsageError (error_message.h), a TUM recording written at full size (tum_recording.h), and the
# pixel checks of the tests that look at pictures (pixel_checks.h, header-only: its users link
# rotlab_render). Included as "support/NAME.h".
add_library(rotlab_test_support STATIC run_process.cpp)
target_include_directories(rotlab_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(rotlab_test_support PUBLIC GTest::gtest PRIVATE rotlab_warnings)
