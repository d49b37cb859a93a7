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

# rotlab_gtests(TARGET [COST SECONDS] [PROPERTIES ...]): a GoogleTest binary's tests, for ctest.
# Normally one ctest test per TEST (gtest_discover_tests). Under the sanitizers, one ctest test
# for the whole binary, run in one process: a sanitized process takes about 0.2 s to start and
# to check for leaks at exit, and 450 one-TEST processes spent 90 s of CPU on that alone (of
# CI's 15 minutes); gtest's output, printed on failure, names each failing TEST. COST: the
# binary's seconds under the sanitizers, so that on a fresh build (no timings yet) ctest starts
# the long ones first. PROPERTIES: ctest properties for every test made.
function(rotlab_gtests target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "COST" "PROPERTIES")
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
