# rotlab_ui: Dear ImGui panels over AppState, and the frame function (ui work).
add_library(rotlab_ui STATIC frame.cpp)
target_include_directories(rotlab_ui PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(rotlab_ui PUBLIC rotlab_render PRIVATE rotlab_warnings)
