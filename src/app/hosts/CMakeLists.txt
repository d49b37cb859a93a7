# rotlab_hosts: what owns a GL context and feeds the frame its input: the GLFW window and
# libOSMesa's offscreen buffer (dlopen()ed at run time, never linked), and the heap tuning both use.
if(EMSCRIPTEN)
  # The page's host: a WebGL 2 canvas through emscripten's GLFW.
  add_library(rotlab_hosts STATIC host_web.cpp glfw_input.cpp)
  target_link_libraries(rotlab_hosts PUBLIC rotlab_ui rotlab_touch PRIVATE rotlab_warnings)
  return()
endif()
add_library(rotlab_hosts STATIC host_glfw.cpp host_osmesa.cpp glfw_input.cpp heap_tuning.cpp)
target_link_libraries(rotlab_hosts PUBLIC rotlab_ui PRIVATE rotlab_warnings ${CMAKE_DL_LIBS})
# GLFW 3.3 from Debian (libglfw3-dev) through pkg-config.
pkg_check_modules(GLFW3 REQUIRED IMPORTED_TARGET glfw3)
target_link_libraries(rotlab_hosts PUBLIC PkgConfig::GLFW3)
