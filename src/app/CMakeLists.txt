# The app layer: the entry point, the calculator, the state file and the two hosts.

# --- no GL: calculator, argument parsing, state file ---
find_package(nlohmann_json REQUIRED)
add_library(rotlab_app_core STATIC
  bounded_read.cpp
  cli_args.cpp
  options.cpp
  output_format.cpp
  capture_options.cpp
  window_options.cpp
  calc.cpp
  calc_cli.cpp
  calc_output.cpp
  keys_csv.cpp
  state_file.cpp
  output_files.cpp
  web_link.cpp        # the web page's link codec; pure, tested natively
  touch_gestures.cpp)  # the web page's touch gestures; pure, tested natively
target_link_libraries(rotlab_app_core
  PUBLIC rotlab_math nlohmann_json::nlohmann_json
  PRIVATE rotlab_warnings)

# --- GL hosts: capture/OSMesa, window/GLFW ---
if(ROTLAB_BUILD_GUI)
  include(demos.cmake)
  include(hosts.cmake)
endif()

add_executable(rotlab main.cpp)
target_link_libraries(rotlab PRIVATE rotlab_app_core rotlab_warnings)
if(ROTLAB_BUILD_GUI)
  target_link_libraries(rotlab PRIVATE rotlab_hosts)
  target_compile_definitions(rotlab PRIVATE ROTLAB_HAS_GUI)
endif()
# The binary lands at build/rotlab.
set_target_properties(rotlab PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
