# rotlab_render: GL objects, meshes, shaders, the offscreen target. GL only (render work).
add_library(rotlab_render STATIC gl_loader.cpp)
target_include_directories(rotlab_render PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(rotlab_render PUBLIC rotlab_math PRIVATE rotlab_warnings)
