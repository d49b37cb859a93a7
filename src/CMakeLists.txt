# The layers, each a folder and a library, arrows pointing down only:
#   app -> ui -> sandbox -> math,  ui -> render -> math
# The web build (emscripten, scripts/build-web.sh) uses these same definitions; where a layer
# differs there (the GL loader, Dear ImGui, the host) the folder's CMakeLists says so.

# rotlab_embed_text(TARGET shaders|demos SOURCE_DIR [GLSL_ES]): compiles the text files of
# SOURCE_DIR into TARGET as string literals (embed_text.cmake), regenerated when they change.
set(ROTLAB_EMBED_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/embed_text.cmake)
function(rotlab_embed_text target kind source_dir)
  cmake_parse_arguments(PARSE_ARGV 3 arg "GLSL_ES" "" "")
  if(kind STREQUAL "shaders")
    file(GLOB inputs CONFIGURE_DEPENDS ${source_dir}/*.vert ${source_dir}/*.geom ${source_dir}/*.frag)
  else()
    file(GLOB inputs CONFIGURE_DEPENDS ${source_dir}/*.json)
    list(APPEND inputs ${source_dir}/demos.txt)
  endif()
  set(output ${CMAKE_CURRENT_BINARY_DIR}/embedded_${kind}.cpp)
  add_custom_command(
    OUTPUT ${output}
    COMMAND ${CMAKE_COMMAND} -DKIND=${kind} -DSOURCE_DIR=${source_dir} -DOUTPUT=${output}
            -DGLSL_ES=${arg_GLSL_ES} -P ${ROTLAB_EMBED_SCRIPT}
    DEPENDS ${inputs} ${ROTLAB_EMBED_SCRIPT}
    COMMENT "Embedding ${source_dir}"
    VERBATIM)
  target_sources(${target} PRIVATE ${output})
endfunction()

add_subdirectory(math)
if(ROTLAB_BUILD_GUI)
  add_subdirectory(render)
endif()
add_subdirectory(sandbox)
if(ROTLAB_BUILD_GUI)
  add_subdirectory(ui)
endif()
add_subdirectory(app)
