# rotlab_window: the interactive window's loop (GLFW, OpenGL 3.3 core) and its options.
add_library(rotlab_window STATIC window.cpp window_options.cpp)
target_link_libraries(rotlab_window PUBLIC rotlab_ui rotlab_hosts rotlab_files rotlab_touch PRIVATE rotlab_warnings)
