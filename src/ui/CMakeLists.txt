# rotlab_ui: the frame and its Dear ImGui panels, one file a panel, and the scenes they draw.

set(ROTLAB_UI_SOURCES
  frame.cpp panel_style.cpp toolbar.cpp pane_tabs.cpp inspector.cpp pane_numbers.cpp overlay.cpp help.cpp
  formulas_panel.cpp caption.cpp euler_scene.cpp code_panel.cpp drag_style_ui.cpp s3_scene.cpp
  demo_card.cpp timeline.cpp)
if(EMSCRIPTEN)
  # The page's Dear ImGui is built from its sources (third_party/imgui.cmake).
  add_library(rotlab_ui STATIC ${ROTLAB_UI_SOURCES})
  target_link_libraries(rotlab_ui PUBLIC rotlab_sandbox rotlab_render rotlab_imgui_web PRIVATE rotlab_warnings)
  return()
endif()

# Dear ImGui 1.86 from Debian (libimgui-dev): the core and the GLFW backend from libimgui.a;
# the OpenGL3 backend compiled here from the source Debian ships, with every GL call through
# glad (force-included), because libimgui.a's copy loads GL through libGL/GLX and draws
# nothing under OSMesa.
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
set(ROTLAB_IMGUI_BACKENDS /usr/share/doc/libimgui-dev/examples/backends)
add_library(rotlab_imgui_opengl3 STATIC ${ROTLAB_IMGUI_BACKENDS}/imgui_impl_opengl3.cpp)
target_compile_definitions(rotlab_imgui_opengl3 PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM)
target_compile_options(rotlab_imgui_opengl3 PRIVATE -include ${ROTLAB_GLAD_HEADER} -w)
target_include_directories(rotlab_imgui_opengl3 PRIVATE /usr/include/imgui/backends)
target_link_libraries(rotlab_imgui_opengl3 PUBLIC PkgConfig::IMGUI rotlab_glad)

add_library(rotlab_ui STATIC ${ROTLAB_UI_SOURCES})
target_link_libraries(rotlab_ui
  PUBLIC rotlab_sandbox rotlab_render rotlab_imgui_opengl3 PkgConfig::IMGUI
  PRIVATE rotlab_warnings)
