# rotlab_math: the notes' formulas. Pure C++ and GLM; no GL, no UI.
add_library(rotlab_math STATIC
  quat.cpp power.cpp rbt.cpp euler.cpp interpolation.cpp arcball.cpp spline.cpp)
target_include_directories(rotlab_math PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(rotlab_math PUBLIC glm::glm PRIVATE rotlab_warnings)
