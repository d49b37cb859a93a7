# tests/app: owned by the app (calc) work.
#   rotlab_app_tests       unit tests of the shared CLI value parsers and the state file
#   rotlab_calc_cli_tests  runs the built `rotlab calc` binary on good and bad input

add_executable(rotlab_app_tests cli_args_test.cpp state_file_test.cpp calc_output_test.cpp
  web_link_test.cpp)
target_link_libraries(rotlab_app_tests PRIVATE rotlab_app_core GTest::gtest_main rotlab_warnings)
gtest_discover_tests(rotlab_app_tests DISCOVERY_TIMEOUT 60)

find_package(nlohmann_json REQUIRED)
add_executable(rotlab_calc_cli_tests calc_cli_test.cpp run_process.cpp)
target_link_libraries(rotlab_calc_cli_tests
  PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main rotlab_warnings)
target_compile_definitions(rotlab_calc_cli_tests PRIVATE ROTLAB_BINARY="$<TARGET_FILE:rotlab>")
add_dependencies(rotlab_calc_cli_tests rotlab)
gtest_discover_tests(rotlab_calc_cli_tests DISCOVERY_TIMEOUT 60)

# The heap tuning the GL hosts apply. glibc's malloc only: ASan's allocator replaces it (and
# ignores mallopt), so the sanitizer build has nothing here to test.
if(TARGET rotlab_hosts AND NOT ROTLAB_SANITIZE)
  add_executable(rotlab_heap_tuning_tests heap_tuning_test.cpp)
  target_link_libraries(rotlab_heap_tuning_tests PRIVATE rotlab_hosts GTest::gtest_main rotlab_warnings)
  gtest_discover_tests(rotlab_heap_tuning_tests DISCOVERY_TIMEOUT 60)
endif()
