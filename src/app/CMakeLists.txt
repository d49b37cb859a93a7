# The app layer: the programs (calc, capture, the window, the page), the file formats they read
# and write, their option parser and the hosts that own a GL context. A folder a library.
add_subdirectory(cli)
add_subdirectory(files)
if(EMSCRIPTEN)
  # The page: the web host and the page's loop (web/).
  add_subdirectory(hosts)
  add_subdirectory(web)
  return()
endif()
add_subdirectory(calc)
add_subdirectory(web)
if(ROTLAB_BUILD_GUI)
  add_subdirectory(hosts)
  add_subdirectory(capture)
  add_subdirectory(window)
endif()

add_executable(rotlab main.cpp)
target_link_libraries(rotlab PRIVATE rotlab_calc rotlab_files rotlab_cli rotlab_warnings)
if(ROTLAB_BUILD_GUI)
  target_link_libraries(rotlab PRIVATE rotlab_capture rotlab_window)
  target_compile_definitions(rotlab PRIVATE ROTLAB_HAS_GUI)
endif()
# The binary lands at build/rotlab.
set_target_properties(rotlab PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
