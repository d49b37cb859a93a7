# Tests mirror the source tree: tests/math, tests/app, tests/render, tests/ui.
find_package(GTest REQUIRED)
include(GoogleTest)
add_subdirectory(math)
add_subdirectory(app)
if(ROTLAB_BUILD_GUI)
  add_subdirectory(render)
  add_subdirectory(ui)
endif()
