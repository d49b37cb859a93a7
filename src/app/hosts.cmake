# rotlab_hosts: the OSMesa capture host (capture.cpp, host_osmesa.cpp), the GLFW window host
# (window.cpp, host_glfw.cpp, glfw_input.cpp) and capture's animation encoders.
add_library(rotlab_hosts STATIC
  ${CMAKE_CURRENT_LIST_DIR}/capture.cpp
  ${CMAKE_CURRENT_LIST_DIR}/host_osmesa.cpp
  ${CMAKE_CURRENT_LIST_DIR}/window.cpp
  ${CMAKE_CURRENT_LIST_DIR}/host_glfw.cpp
  ${CMAKE_CURRENT_LIST_DIR}/glfw_input.cpp
  ${CMAKE_CURRENT_LIST_DIR}/heap_tuning.cpp
  ${CMAKE_CURRENT_LIST_DIR}/animation_writer.cpp
  ${CMAKE_CURRENT_LIST_DIR}/gif_lzw.cpp)
target_link_libraries(rotlab_hosts PUBLIC rotlab_ui rotlab_app_core rotlab_demos PRIVATE rotlab_warnings)
# libOSMesa is dlopen()ed at run time (app/host_osmesa.h), never linked.
target_link_libraries(rotlab_hosts PRIVATE ${CMAKE_DL_LIBS})
# The window: GLFW 3.3 from Debian (libglfw3-dev) through pkg-config.
pkg_check_modules(GLFW3 REQUIRED IMPORTED_TARGET glfw3)
target_link_libraries(rotlab_hosts PUBLIC PkgConfig::GLFW3)
# Capture's .webp/.gif outputs (libwebp-dev, libgif-dev, libimagequant-dev).
pkg_check_modules(WEBPMUX REQUIRED IMPORTED_TARGET libwebpmux)
pkg_check_modules(IMAGEQUANT REQUIRED IMPORTED_TARGET imagequant)
find_library(ROTLAB_GIF_LIBRARY gif REQUIRED)
target_link_libraries(rotlab_hosts PRIVATE PkgConfig::WEBPMUX PkgConfig::IMAGEQUANT ${ROTLAB_GIF_LIBRARY})
