# Tests mirror the source tree: tests/math, tests/app, tests/render, tests/ui.
find_package(GTest REQUIRED)
include(GoogleTest)
# Test code compiles without optimization, whatever the build type: at -O2 it was two thirds of
# a fresh build's compile time, and it runs in seconds either way. The code under test (src/)
# keeps the build type's flags. x86-64's SSE2 arithmetic rounds the same at -O0 as at -O2 (no
# FMA contraction without -march), so every exact comparison means what it meant.
add_compile_options(-O0)
add_subdirectory(math)
add_subdirectory(app)
add_subdirectory(fuzz)  # the fuzz targets' seed corpora, replayed (tests/fuzz/CMakeLists.txt)
if(ROTLAB_BUILD_GUI)
  add_subdirectory(render)
  add_subdirectory(ui)
endif()
