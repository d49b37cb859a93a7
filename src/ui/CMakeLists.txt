# rotlab_ui_core: the pure half of the ui layer (layout, pane cameras, arcball input,
# playback). No GL, no ImGui: the ui tests and capture's --pane crop link only this.
add_library(rotlab_ui_core STATIC
  layout.cpp pane_view.cpp input.cpp formulas.cpp euler_view.cpp s3_scene.cpp demo_library.cpp
  keyframes.cpp polyline.cpp text_wrap.cpp)
target_include_directories(rotlab_ui_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
# render/scene.h is used for its PixelRect struct only (header, no GL calls).
target_link_libraries(rotlab_ui_core PUBLIC rotlab_math PRIVATE rotlab_warnings)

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

add_library(rotlab_ui STATIC
  frame.cpp panel_style.cpp toolbar.cpp pane_tabs.cpp inspector.cpp pane_numbers.cpp overlay.cpp help.cpp
  formulas_panel.cpp caption.cpp euler_scene.cpp code_panel.cpp drag_style_ui.cpp s3_view.cpp
  demo_card.cpp timeline.cpp)
target_include_directories(rotlab_ui PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(rotlab_ui
  PUBLIC rotlab_ui_core rotlab_render rotlab_imgui_opengl3 PkgConfig::IMGUI
  PRIVATE rotlab_warnings)
