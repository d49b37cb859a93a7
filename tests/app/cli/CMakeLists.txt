# tests/app/cli: the shared value parsers and their messages (cli_args.h), escaped for a
# terminal, and the option tables of capture and the window read by the one parser (options.h).
add_executable(rotlab_cli_tests cli_args_test.cpp escape_test.cpp)
target_link_libraries(rotlab_cli_tests PRIVATE rotlab_cli rotlab_test_support GTest::gtest_main rotlab_warnings)
if(ROTLAB_BUILD_GUI)
  # The tables live beside their programs, which draw with GL.
  target_sources(rotlab_cli_tests PRIVATE options_test.cpp)
  target_link_libraries(rotlab_cli_tests PRIVATE rotlab_capture rotlab_window)
endif()
rotlab_gtests(rotlab_cli_tests)
