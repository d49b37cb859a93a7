# rotlab_render: the GL loader, GL objects, meshes, shaders, readback and PNG encoding.
# GL only (no GLFW, no ImGui). Every GL call goes through glad's function pointers.

if(EMSCRIPTEN)
  # WebGL 2: GLES3 headers, linked by emscripten; the shaders as GLSL ES 3.00. No readback or
  # PNG: the page only draws.
  add_library(rotlab_render STATIC
    geometry.cpp gl_loader_web.cpp gpu_mesh.cpp scene.cpp shader_program.cpp shader_sources.cpp)
  target_include_directories(rotlab_render PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(rotlab_render PUBLIC rotlab_math PRIVATE rotlab_warnings)
  rotlab_embed_text(rotlab_render shaders ${PROJECT_SOURCE_DIR}/shaders GLSL_ES)
  return()
endif()

# --- glad: a GL 3.3 core loader generated at build time by Debian's python3-glad ---------
# --reproducible makes glad use the GL spec it ships instead of downloading the latest one.
find_program(ROTLAB_GLAD_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
execute_process(COMMAND ${ROTLAB_GLAD_PYTHON} -c "import glad"
                RESULT_VARIABLE rotlab_glad_missing OUTPUT_QUIET ERROR_QUIET)
if(rotlab_glad_missing)
  message(FATAL_ERROR "glad not found for ${ROTLAB_GLAD_PYTHON}: apt-get install python3-glad")
endif()
set(ROTLAB_GLAD_DIR ${PROJECT_BINARY_DIR}/glad)
add_custom_command(
  OUTPUT ${ROTLAB_GLAD_DIR}/src/gl.c ${ROTLAB_GLAD_DIR}/include/glad/gl.h
         ${ROTLAB_GLAD_DIR}/include/KHR/khrplatform.h
  COMMAND ${ROTLAB_GLAD_PYTHON} -m glad --api gl:core=3.3 --out-path ${ROTLAB_GLAD_DIR}
          --reproducible --quiet c
  COMMENT "Generating the glad GL 3.3 core loader"
  VERBATIM)
add_library(rotlab_glad STATIC ${ROTLAB_GLAD_DIR}/src/gl.c)
# SYSTEM: glad's generated header is not ours to keep -Wpedantic-clean.
target_include_directories(rotlab_glad SYSTEM PUBLIC ${ROTLAB_GLAD_DIR}/include)
set_target_properties(rotlab_glad PROPERTIES POSITION_INDEPENDENT_CODE ON)
# The header to force-include when compiling Dear ImGui's OpenGL3 backend with
# IMGUI_IMPL_OPENGL_LOADER_CUSTOM (see ui/CMakeLists.txt).
set(ROTLAB_GLAD_HEADER ${ROTLAB_GLAD_DIR}/include/glad/gl.h CACHE INTERNAL "glad's gl.h")

find_package(PNG REQUIRED)
add_library(rotlab_render STATIC
  geometry.cpp
  gl_loader.cpp
  gpu_mesh.cpp
  image.cpp
  png.cpp
  readback.cpp
  scene.cpp
  shader_program.cpp
  shader_sources.cpp)
target_include_directories(rotlab_render PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(rotlab_render PUBLIC rotlab_math rotlab_glad PRIVATE PNG::PNG rotlab_warnings)
rotlab_embed_text(rotlab_render shaders ${PROJECT_SOURCE_DIR}/shaders)
