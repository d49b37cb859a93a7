# The web build (emscripten, scripts/build-web.sh): the same layers as the native build —
# math, render (WebGL 2 instead of glad), ui (Dear ImGui from third_party/, built for
# emscripten), the link codec and the web host — linked into rotlab.html/.js/.wasm, of which
# build-web/index.html is the page. Debian's emscripten 3.1.6 with its frozen, prebuilt cache:
# no ports (they download), GLFW is emscripten's own (-sUSE_GLFW=3).
set(ROTLAB_ROOT ${CMAKE_CURRENT_LIST_DIR}/../..)
cmake_path(NORMAL_PATH ROTLAB_ROOT)

# Header-only GLM and nlohmann-json from Debian, reached through include folders holding only
# them (never -I/usr/include: its C library headers would shadow emscripten's).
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

# Exceptions carry the state codec's errors (a bad link); emscripten disables them by default.
add_compile_options(-fexceptions)
add_link_options(-fexceptions)

include(${ROTLAB_ROOT}/third_party/imgui.cmake)
add_subdirectory(${ROTLAB_ROOT}/src/math ${PROJECT_BINARY_DIR}/math)

# --- render: WebGL 2 (GLES3 headers, linked), shaders embedded with `#version 300 es` ---
set(ROTLAB_SHADER_DIR ${ROTLAB_ROOT}/shaders)
file(GLOB ROTLAB_SHADER_FILES CONFIGURE_DEPENDS ${ROTLAB_SHADER_DIR}/*.vert ${ROTLAB_SHADER_DIR}/*.frag)
set(ROTLAB_EMBEDDED_SHADERS ${PROJECT_BINARY_DIR}/embedded_shaders_es.cpp)
add_custom_command(
  OUTPUT ${ROTLAB_EMBEDDED_SHADERS}
  COMMAND ${CMAKE_COMMAND} -DSHADER_DIR=${ROTLAB_SHADER_DIR} -DOUTPUT=${ROTLAB_EMBEDDED_SHADERS}
          -DGLSL_ES=ON -P ${ROTLAB_ROOT}/src/render/embed_shaders.cmake
  DEPENDS ${ROTLAB_SHADER_FILES} ${ROTLAB_ROOT}/src/render/embed_shaders.cmake
  COMMENT "Embedding shaders/ as GLSL ES 3.00"
  VERBATIM)
set(ROTLAB_RENDER_DIR ${ROTLAB_ROOT}/src/render)
add_library(rotlab_render STATIC
  ${ROTLAB_RENDER_DIR}/geometry.cpp
  ${ROTLAB_RENDER_DIR}/gl_loader_web.cpp
  ${ROTLAB_RENDER_DIR}/gpu_mesh.cpp
  ${ROTLAB_RENDER_DIR}/scene.cpp
  ${ROTLAB_RENDER_DIR}/shader_program.cpp
  ${ROTLAB_EMBEDDED_SHADERS})
target_include_directories(rotlab_render PUBLIC ${ROTLAB_ROOT}/src)
target_link_libraries(rotlab_render PUBLIC rotlab_math PRIVATE rotlab_warnings)

# --- ui: every file of the native rotlab_ui_core + rotlab_ui (a panel is a file: a new
# panel joins the web build without an edit here) ---
set(ROTLAB_UI_DIR ${ROTLAB_ROOT}/src/ui)
file(GLOB ROTLAB_UI_SOURCES CONFIGURE_DEPENDS ${ROTLAB_UI_DIR}/*.cpp)
add_library(rotlab_ui STATIC ${ROTLAB_UI_SOURCES})
target_include_directories(rotlab_ui PUBLIC ${ROTLAB_ROOT}/src)
target_link_libraries(rotlab_ui PUBLIC rotlab_render rotlab_imgui_web PRIVATE rotlab_warnings)

# --- app: the state codec, the link codec, the web host and its main ---
set(ROTLAB_APP_DIR ${ROTLAB_ROOT}/src/app)
add_library(rotlab_web_core STATIC
  ${ROTLAB_APP_DIR}/cli_args.cpp ${ROTLAB_APP_DIR}/state_file.cpp ${ROTLAB_APP_DIR}/output_files.cpp
  ${ROTLAB_APP_DIR}/web_link.cpp ${ROTLAB_APP_DIR}/touch_gestures.cpp ${ROTLAB_APP_DIR}/bounded_read.cpp)
target_include_directories(rotlab_web_core PUBLIC ${ROTLAB_ROOT}/src ${ROTLAB_WEB_INCLUDE})
target_link_libraries(rotlab_web_core PUBLIC rotlab_math PRIVATE rotlab_warnings)

# The demos (app/demo.h), embedded as in the native build (demos.cmake): the Demos menu and
# `#demo=NAME`.
set(ROTLAB_DEMO_DIR ${ROTLAB_ROOT}/demos)
file(GLOB ROTLAB_DEMO_FILES CONFIGURE_DEPENDS ${ROTLAB_DEMO_DIR}/*.json)
set(ROTLAB_EMBEDDED_DEMOS ${PROJECT_BINARY_DIR}/embedded_demos.cpp)
add_custom_command(
  OUTPUT ${ROTLAB_EMBEDDED_DEMOS}
  COMMAND ${CMAKE_COMMAND} -DDEMO_DIR=${ROTLAB_DEMO_DIR} -DOUTPUT=${ROTLAB_EMBEDDED_DEMOS}
          -P ${ROTLAB_APP_DIR}/embed_demos.cmake
  DEPENDS ${ROTLAB_DEMO_FILES} ${ROTLAB_DEMO_DIR}/demos.txt ${ROTLAB_APP_DIR}/embed_demos.cmake
  COMMENT "Embedding demos/"
  VERBATIM)
add_library(rotlab_web_demos STATIC
  ${ROTLAB_APP_DIR}/demo.cpp ${ROTLAB_APP_DIR}/input_script.cpp ${ROTLAB_EMBEDDED_DEMOS})
target_link_libraries(rotlab_web_demos PUBLIC rotlab_ui rotlab_web_core PRIVATE rotlab_warnings)

# The three DejaVu faces, subset at build time to the ranges the atlas loads (frame.cpp's
# kGlyphRanges), embedded at the paths frame.cpp opens.
find_program(ROTLAB_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
set(ROTLAB_WEB_FONTS ${PROJECT_BINARY_DIR}/fonts)
set(ROTLAB_WEB_FONT_FILES
  ${ROTLAB_WEB_FONTS}/DejaVuSans.ttf ${ROTLAB_WEB_FONTS}/DejaVuSansMono.ttf
  ${ROTLAB_WEB_FONTS}/DejaVuSans-Bold.ttf)
add_custom_command(
  OUTPUT ${ROTLAB_WEB_FONT_FILES}
  COMMAND ${ROTLAB_SYSTEM_PYTHON} ${ROTLAB_ROOT}/third_party/subset-fonts.py
          ${ROTLAB_UI_DIR}/frame.cpp ${ROTLAB_WEB_FONTS}
  DEPENDS ${ROTLAB_ROOT}/third_party/subset-fonts.py ${ROTLAB_UI_DIR}/frame.cpp
  COMMENT "Subsetting the DejaVu fonts"
  VERBATIM)
add_custom_target(rotlab_web_fonts DEPENDS ${ROTLAB_WEB_FONT_FILES})

set(ROTLAB_WEB_SHELL ${ROTLAB_APP_DIR}/web_shell.html)
set(ROTLAB_WEB_LINK_OPTIONS
  -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2
  -sALLOW_MEMORY_GROWTH=1
  -sMINIFY_HTML=0  # Debian's HTML minifier step is broken
  -sEXPORTED_RUNTIME_METHODS=ccall,UTF8ToString
  --shell-file ${ROTLAB_WEB_SHELL})

add_executable(rotlab_web ${ROTLAB_APP_DIR}/host_web.cpp ${ROTLAB_APP_DIR}/glfw_input.cpp
  ${ROTLAB_APP_DIR}/web_main.cpp)
target_link_libraries(rotlab_web PRIVATE rotlab_web_demos rotlab_ui rotlab_web_core rotlab_warnings)
add_dependencies(rotlab_web rotlab_web_fonts)
target_link_options(rotlab_web PRIVATE ${ROTLAB_WEB_LINK_OPTIONS}
  -sEXPORTED_FUNCTIONS=_main,_rotlab_quat_pane_arcball_circle,_rotlab_layout_rect,_rotlab_touch
  --embed-file ${ROTLAB_WEB_FONTS}@/usr/share/fonts/truetype/dejavu)
set_target_properties(rotlab_web PROPERTIES OUTPUT_NAME rotlab SUFFIX .html
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}
  LINK_DEPENDS "${ROTLAB_WEB_SHELL};${ROTLAB_WEB_FONT_FILES}")
# The page is index.html (it loads rotlab.js, which loads rotlab.wasm).
add_custom_command(TARGET rotlab_web POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E rename ${PROJECT_BINARY_DIR}/rotlab.html ${PROJECT_BINARY_DIR}/index.html
  VERBATIM)

# scripts/bench-web.sh's page: build-web/bench/rotlab_bench.html, the full UI beside Dear
# ImGui's demo window in one run (bench/web_frame_bench.cpp). Not part of the hosted page.
add_executable(rotlab_web_bench ${ROTLAB_APP_DIR}/host_web.cpp ${ROTLAB_APP_DIR}/glfw_input.cpp
  ${ROTLAB_ROOT}/bench/web_frame_bench.cpp)
target_link_libraries(rotlab_web_bench PRIVATE rotlab_ui rotlab_web_core rotlab_imgui_web_demo rotlab_warnings)
add_dependencies(rotlab_web_bench rotlab_web_fonts)
target_link_options(rotlab_web_bench PRIVATE ${ROTLAB_WEB_LINK_OPTIONS}
  --embed-file ${ROTLAB_WEB_FONTS}@/usr/share/fonts/truetype/dejavu)
set_target_properties(rotlab_web_bench PROPERTIES OUTPUT_NAME rotlab_bench SUFFIX .html
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench
  LINK_DEPENDS "${ROTLAB_WEB_SHELL};${ROTLAB_WEB_FONT_FILES}")
