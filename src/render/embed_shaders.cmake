# Run at build time (cmake -P): writes OUTPUT, a C++ file holding every shader in SHADER_DIR
# (*.vert, *.geom, *.frag) as a raw string literal, so the binary needs no files at run time.
#   cmake -DSHADER_DIR=<dir> -DOUTPUT=<file.cpp> [-DGLSL_ES=ON] -P embed_shaders.cmake
# GLSL_ES (the web build): each shader's first line `#version 330 core` becomes
# `#version 300 es` and default precisions (WebGL 2 takes no desktop GLSL); the rest is as is.
file(GLOB shader_files LIST_DIRECTORIES false
     "${SHADER_DIR}/*.vert" "${SHADER_DIR}/*.geom" "${SHADER_DIR}/*.frag")
list(SORT shader_files)
set(delimiter "rotlab_glsl")
set(entries "")
foreach(shader_file IN LISTS shader_files)
  get_filename_component(shader_name "${shader_file}" NAME)
  file(READ "${shader_file}" shader_text)
  if(GLSL_ES)
    string(FIND "${shader_text}" "#version 330 core\n" version_at)
    if(NOT version_at EQUAL 0)
      message(FATAL_ERROR "${shader_file}: the first line is not `#version 330 core`")
    endif()
    string(SUBSTRING "${shader_text}" 18 -1 shader_body)
    set(shader_text "#version 300 es\nprecision highp float;\nprecision highp int;\n${shader_body}")
  endif()
  string(FIND "${shader_text}" ")${delimiter}\"" clash)
  if(NOT clash EQUAL -1)
    message(FATAL_ERROR "${shader_file} contains the raw-string delimiter )${delimiter}\"")
  endif()
  string(APPEND entries "    {\"${shader_name}\", R\"${delimiter}(${shader_text})${delimiter}\"},\n")
endforeach()
set(content "// Generated from shaders/ by src/render/embed_shaders.cmake at build time. Do not edit.
#include \"render/shader_sources.h\"

#include <stdexcept>
#include <string>

namespace rotlab::render {
namespace {

struct EmbeddedShader {
    std::string_view name;
    std::string_view text;
};

constexpr EmbeddedShader kShaders[] = {
${entries}};

}  // namespace

std::string_view shaderSource(std::string_view fileName) {
    for (const EmbeddedShader& shader : kShaders) {
        if (shader.name == fileName) return shader.text;
    }
    throw std::runtime_error(\"no shader named \" + std::string(fileName) + \" in shaders/\");
}

}  // namespace rotlab::render
")
# Only touch the file when the text changes, so an unrelated rebuild recompiles nothing.
if(EXISTS "${OUTPUT}")
  file(READ "${OUTPUT}" previous)
  if(previous STREQUAL content)
    return()
  endif()
endif()
file(WRITE "${OUTPUT}" "${content}")
