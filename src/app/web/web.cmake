# The page (emscripten only): rotlab.html/.js/.wasm, of which build-web/index.html is the page,
# linked from the same libraries as the native programs, with emscripten's GLFW
# (-sUSE_GLFW=3) and the fonts embedded; and the web benchmark's page.
set(ROTLAB_ROOT ${PROJECT_SOURCE_DIR})
set(ROTLAB_UI_DIR ${ROTLAB_ROOT}/src/ui)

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

set(ROTLAB_WEB_SHELL ${CMAKE_CURRENT_LIST_DIR}/web_shell.html)
set(ROTLAB_WEB_LINK_OPTIONS
  -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2
  -sALLOW_MEMORY_GROWTH=1
  -sMINIFY_HTML=0  # Debian's HTML minifier step is broken
  -sEXPORTED_RUNTIME_METHODS=ccall,UTF8ToString
  --shell-file ${ROTLAB_WEB_SHELL})

add_executable(rotlab_web web_main.cpp)
target_link_libraries(rotlab_web PRIVATE rotlab_hosts rotlab_files rotlab_touch rotlab_warnings)
add_dependencies(rotlab_web rotlab_web_fonts)
target_link_options(rotlab_web PRIVATE ${ROTLAB_WEB_LINK_OPTIONS}
  -sEXPORTED_FUNCTIONS=_main,_rotlab_quat_pane_arcball_circle,_rotlab_layout_rect,_rotlab_touch,_rotlab_open_keys,_rotlab_key_file_unreadable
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
add_executable(rotlab_web_bench ${ROTLAB_ROOT}/bench/web_frame_bench.cpp)
target_link_libraries(rotlab_web_bench PRIVATE rotlab_hosts rotlab_files rotlab_imgui_web_demo rotlab_warnings)
add_dependencies(rotlab_web_bench rotlab_web_fonts)
target_link_options(rotlab_web_bench PRIVATE ${ROTLAB_WEB_LINK_OPTIONS}
  --embed-file ${ROTLAB_WEB_FONTS}@/usr/share/fonts/truetype/dejavu)
set_target_properties(rotlab_web_bench PROPERTIES OUTPUT_NAME rotlab_bench SUFFIX .html
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench
  LINK_DEPENDS "${ROTLAB_WEB_SHELL};${ROTLAB_WEB_FONT_FILES}")
