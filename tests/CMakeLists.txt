# Tests mirror the source tree: tests/math, tests/render, tests/sandbox, tests/ui and
# tests/app/<folder> test what the folder of the same name under src/ holds; tests/support is
# the library they share. tests/golden (the golden pictures, checked by tests/app/capture),
# tests/fuzz (fuzz targets and their seed corpora) and tests/web (the page in headless
# Chromium, run by tests/web/run.sh) keep their own data and harnesses.
find_package(GTest REQUIRED)
include(GoogleTest)
# Test code compiles without optimization, whatever the build type: at -O2 it is two thirds of
# a fresh build's compile time, and it runs in seconds either way. The code under test (src/)
# keeps the build type's flags. x86-64's SSE2 arithmetic rounds the same at -O0 as at -O2 (no
# FMA contraction without -march), so every exact comparison means what it meant.
add_compile_options(-O0)

# <gtest/gtest.h> precompiled once (rotlab_test_pch) and reused by every GoogleTest binary:
# parsing it is about 0.5 to 0.9 CPU-s of each of the 48 test files' compile under the
# sanitizers. Off by default under ccache, which compiles a file using a precompiled header
# uncached unless its sloppiness allows it. Only <gtest/gtest.h>: a larger header (with
# nlohmann/json or GLM) costs the files that do not use it more to load than it saves the rest.
if(CMAKE_CXX_COMPILER_LAUNCHER MATCHES "ccache")
  set(rotlab_test_pch_default OFF)
else()
  set(rotlab_test_pch_default ON)
endif()
option(ROTLAB_TEST_PCH "Precompile <gtest/gtest.h> once for the test binaries" ${rotlab_test_pch_default})
if(ROTLAB_TEST_PCH)
  file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/test_pch.cpp
       CONTENT "// The test binaries' precompiled header's own translation unit.\n")
  add_library(rotlab_test_pch OBJECT ${CMAKE_CURRENT_BINARY_DIR}/test_pch.cpp)
  target_link_libraries(rotlab_test_pch PRIVATE GTest::gtest rotlab_warnings)
  target_precompile_headers(rotlab_test_pch PRIVATE <gtest/gtest.h>)
endif()

# Each GoogleTest binary's files compiled as one translation unit (CMake's unity build): what
# they all instantiate (GoogleTest's templates, std::vector<std::string>, nlohmann/json in the
# calc CLI tests) is compiled once per binary instead of once per file: in the sanitizer build
# the test code's compile went from about 129 to 90 CPU-s (docs/performance.md). The files are
# included in their listed order, so each binary registers the same tests in the same order.
# Names in the files' unnamed namespaces must then differ from file to file of a binary.
# Editing one test file recompiles its whole binary: -DROTLAB_TEST_UNITY=OFF for file-by-file
# builds.
option(ROTLAB_TEST_UNITY "Compile each GoogleTest binary's files as one translation unit" ON)

# rotlab_gtests(TARGET [COST SECONDS] [PROPERTIES ...]): a GoogleTest binary's tests, for ctest.
# Normally one ctest test per TEST (gtest_discover_tests). Under the sanitizers, one ctest test
# for the whole binary, run in one process: a sanitized process takes about 0.2 s to start and
# to check for leaks at exit, and 450 one-TEST processes spent 90 s of CPU on that alone (of
# CI's 15 minutes); gtest's output, printed on failure, names each failing TEST. COST: the
# binary's seconds under the sanitizers, so that on a fresh build (no timings yet) ctest starts
# the long ones first. PROPERTIES: ctest properties for every test made.
function(rotlab_gtests target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "COST" "PROPERTIES")
  if(ROTLAB_TEST_UNITY)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
  endif()
  if(ROTLAB_TEST_PCH)
    target_precompile_headers(${target} REUSE_FROM rotlab_test_pch)
  endif()
  if(ROTLAB_SANITIZE)
    add_test(NAME ${target} COMMAND ${target})
    set_tests_properties(${target} PROPERTIES TIMEOUT 900 ${arg_PROPERTIES})
    if(arg_COST)
      set_tests_properties(${target} PROPERTIES COST ${arg_COST})
    endif()
  else()
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES ${arg_PROPERTIES})
  endif()
endfunction()

# The environment of every test that draws with OSMesa: no DISPLAY (the process runner also
# strips it from what the tests spawn), so nothing headless may come to need one. Under
# -DROTLAB_SANITIZE=ON, LeakSanitizer ignores Mesa's own leaks (tests/lsan-osmesa.supp) and
# keeps quiet about it. One variable only: rotlab_gtests (gtest_discover_tests) splits a list
# of them into separate properties.
if(ROTLAB_SANITIZE)
  set(ROTLAB_OSMESA_TEST_ENV
    "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan-osmesa.supp:print_suppressions=0")
else()
  set(ROTLAB_OSMESA_TEST_ENV "DISPLAY=")
endif()

add_subdirectory(support)
add_subdirectory(math)
add_subdirectory(sandbox)
add_subdirectory(app)
add_subdirectory(fuzz)  # the fuzz targets' seed corpora, replayed (tests/fuzz/CMakeLists.txt)
if(ROTLAB_BUILD_GUI)
  add_subdirectory(render)
  add_subdirectory(ui)
endif()
