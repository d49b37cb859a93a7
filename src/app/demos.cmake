# rotlab_demos: the lessons (app/demo.h). demos/*.json are embedded at build time in the order
# of demos/demos.txt (embed_demos.cmake), so `rotlab --demo NAME` needs no files at run time.
# The input script's parser lives here too: the demos replay drags written in its format.
set(ROTLAB_DEMO_DIR ${PROJECT_SOURCE_DIR}/demos)
file(GLOB ROTLAB_DEMO_FILES CONFIGURE_DEPENDS ${ROTLAB_DEMO_DIR}/*.json)
set(ROTLAB_EMBEDDED_DEMOS ${CMAKE_CURRENT_BINARY_DIR}/embedded_demos.cpp)
add_custom_command(
  OUTPUT ${ROTLAB_EMBEDDED_DEMOS}
  COMMAND ${CMAKE_COMMAND} -DDEMO_DIR=${ROTLAB_DEMO_DIR} -DOUTPUT=${ROTLAB_EMBEDDED_DEMOS}
          -P ${CMAKE_CURRENT_LIST_DIR}/embed_demos.cmake
  DEPENDS ${ROTLAB_DEMO_FILES} ${ROTLAB_DEMO_DIR}/demos.txt ${CMAKE_CURRENT_LIST_DIR}/embed_demos.cmake
  COMMENT "Embedding demos/"
  VERBATIM)
add_library(rotlab_demos STATIC
  ${CMAKE_CURRENT_LIST_DIR}/demo.cpp
  ${CMAKE_CURRENT_LIST_DIR}/input_script.cpp
  ${ROTLAB_EMBEDDED_DEMOS})
target_link_libraries(rotlab_demos PUBLIC rotlab_ui_core rotlab_app_core PRIVATE rotlab_warnings)
