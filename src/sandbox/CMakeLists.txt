# rotlab_sandbox: the app's state and everything computed from it without drawing: input,
# playback, the layout, keys and their curves, the panes' view models, the formulas' terms, the
# demo menu. No GL, no ImGui: the tests, capture's crops and the file formats link only this.
add_library(rotlab_sandbox STATIC
  input.cpp layout.cpp keyframes.cpp key_curves.cpp pane_view.cpp euler_view.cpp s3_view.cpp formulas.cpp
  demo_library.cpp polyline.cpp text_wrap.cpp)
target_include_directories(rotlab_sandbox PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(rotlab_sandbox PUBLIC rotlab_math PRIVATE rotlab_warnings)
