# tests/app/files: the file formats (src/app/files): the state file (and the old versions in
# tests/app/data), key files, the page's link, output files written all or nothing, the demos.
add_executable(rotlab_files_tests state_file_test.cpp keys_csv_test.cpp output_files_test.cpp
  web_link_test.cpp)
target_link_libraries(rotlab_files_tests
  PRIVATE rotlab_files rotlab_test_support GTest::gtest_main rotlab_warnings)
target_compile_definitions(rotlab_files_tests PRIVATE ROTLAB_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/app/data")
rotlab_gtests(rotlab_files_tests COST 30)

# The key reader's peak heap on a 100,000-row file (its own binary: it counts operator new).
add_executable(rotlab_keys_memory_tests keys_memory_test.cpp)
target_link_libraries(rotlab_keys_memory_tests
  PRIVATE rotlab_files rotlab_test_support GTest::gtest_main rotlab_warnings)
rotlab_gtests(rotlab_keys_memory_tests)

# The demos (demo.h): every built-in demo loads, and its card's claim holds numerically.
add_executable(rotlab_demo_tests demo_test.cpp)
target_link_libraries(rotlab_demo_tests PRIVATE rotlab_files rotlab_test_support GTest::gtest_main rotlab_warnings)
target_compile_definitions(rotlab_demo_tests PRIVATE ROTLAB_DEMO_DIR="${PROJECT_SOURCE_DIR}/demos")
rotlab_gtests(rotlab_demo_tests)
