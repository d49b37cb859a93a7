cmake_minimum_required(VERSION 3.22)
project(rotlab VERSION 0.1.0 LANGUAGES C CXX)

# rotlab: a sandbox for 3D rotations. Layers, arrows pointing down only:
#   app -> ui -> sandbox -> math,  ui -> render -> math
# Every dependency comes from Debian's packages (see README.md).

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(ROTLAB_WERROR "Treat warnings as errors" ON)
option(ROTLAB_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(ROTLAB_BUILD_TESTS "Build the test suite" ON)
option(ROTLAB_BUILD_BENCH "Build the benchmarks" ON)
option(ROTLAB_BUILD_GUI "Build the render/ui layers and the window/capture hosts" ON)
option(ROTLAB_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; -fsanitize=fuzzer,address,undefined)" OFF)

# Warnings for our own targets only (applied per target via rotlab_warnings).
add_library(rotlab_warnings INTERFACE)
target_compile_options(rotlab_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  $<$<BOOL:${ROTLAB_WERROR}>:-Werror>
  # GCC 12 at -O3 (Release) reports false -Wrestrict overlaps inside std::string's
  # operator+ (GCC bug 105329): keep the warning visible, but not fatal, on that compiler.
  $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-error=restrict>)

if(ROTLAB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()

if(ROTLAB_FUZZ)
  # Every object instrumented for coverage and checked by ASan/UBSan; the fuzz binaries add
  # libFuzzer's main at link time (tests/fuzz).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()

if(EMSCRIPTEN)
  # The web page (scripts/build-web.sh): Debian's emscripten 3.1.6 with its frozen, prebuilt
  # cache (no ports: they download). Header-only GLM and nlohmann-json from Debian, reached
  # through a folder holding only them (never -I/usr/include: its C headers would shadow
  # emscripten's); Dear ImGui built from its sources (third_party/imgui.cmake); exceptions on
  # (emscripten disables them by default) for the codecs' errors, a bad link's among them.
  set(ROTLAB_WEB_INCLUDE ${PROJECT_BINARY_DIR}/include)
  file(MAKE_DIRECTORY ${ROTLAB_WEB_INCLUDE})
  foreach(header_dir glm nlohmann)
    if(NOT EXISTS /usr/include/${header_dir})
      message(FATAL_ERROR "/usr/include/${header_dir} missing: apt-get install libglm-dev nlohmann-json3-dev")
    endif()
    file(CREATE_LINK /usr/include/${header_dir} ${ROTLAB_WEB_INCLUDE}/${header_dir} SYMBOLIC)
  endforeach()
  add_library(glm::glm INTERFACE IMPORTED)
  target_include_directories(glm::glm SYSTEM INTERFACE ${ROTLAB_WEB_INCLUDE})
  add_library(nlohmann_json::nlohmann_json INTERFACE IMPORTED)
  target_include_directories(nlohmann_json::nlohmann_json SYSTEM INTERFACE ${ROTLAB_WEB_INCLUDE})
  add_compile_options(-fexceptions)
  add_link_options(-fexceptions)
  include(third_party/imgui.cmake)
  add_subdirectory(src)
  return()
endif()

find_package(PkgConfig REQUIRED)
find_package(glm REQUIRED)
find_package(nlohmann_json REQUIRED)

add_subdirectory(src)

if(ROTLAB_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
elseif(ROTLAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ROTLAB_BUILD_BENCH)
  add_subdirectory(bench)
endif()
