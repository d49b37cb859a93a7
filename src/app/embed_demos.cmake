# Run at build time (cmake -P): writes OUTPUT, a C++ file holding every demo of DEMO_DIR as a
# raw string literal, in the order of DEMO_DIR/demos.txt (one name per line, # comments), so
# `rotlab --demo NAME` needs no files at run time. Every demos/*.json must be listed, and every
# listed name must have its file: a demo is never silently left out of the menu.
#   cmake -DDEMO_DIR=<dir> -DOUTPUT=<file.cpp> -P embed_demos.cmake
file(STRINGS "${DEMO_DIR}/demos.txt" lines ENCODING UTF-8)
set(names "")
foreach(line IN LISTS lines)
  string(REGEX REPLACE "#.*" "" line "${line}")
  string(STRIP "${line}" line)
  if(NOT line STREQUAL "")
    if(NOT line MATCHES "^[a-z0-9-]+$")
      message(FATAL_ERROR "demos.txt: '${line}' is not a demo name (a-z, 0-9, -)")
    endif()
    if(NOT EXISTS "${DEMO_DIR}/${line}.json")
      message(FATAL_ERROR "demos.txt lists '${line}' but there is no ${DEMO_DIR}/${line}.json")
    endif()
    list(APPEND names "${line}")
  endif()
endforeach()
file(GLOB demo_files LIST_DIRECTORIES false "${DEMO_DIR}/*.json")
foreach(demo_file IN LISTS demo_files)
  get_filename_component(demo_name "${demo_file}" NAME_WE)
  list(FIND names "${demo_name}" listed)
  if(listed EQUAL -1)
    message(FATAL_ERROR "${demo_file} is not listed in ${DEMO_DIR}/demos.txt")
  endif()
endforeach()
set(delimiter "rotlab_demo")
set(entries "")
foreach(demo_name IN LISTS names)
  file(READ "${DEMO_DIR}/${demo_name}.json" demo_text)
  string(FIND "${demo_text}" ")${delimiter}\"" clash)
  if(NOT clash EQUAL -1)
    message(FATAL_ERROR "${demo_name}.json contains the raw-string delimiter )${delimiter}\"")
  endif()
  string(APPEND entries "    {\"${demo_name}\", R\"${delimiter}(${demo_text})${delimiter}\"},\n")
endforeach()
set(content "// Generated from demos/ by src/app/embed_demos.cmake at build time. Do not edit.
#include \"app/demo_sources.h\"

namespace rotlab::app {
namespace {

constexpr EmbeddedDemo kDemos[] = {
${entries}};

}  // namespace

std::span<const EmbeddedDemo> embeddedDemos() { return kDemos; }

}  // namespace rotlab::app
")
# Only touch the file when the text changes, so an unrelated rebuild recompiles nothing.
if(EXISTS "${OUTPUT}")
  file(READ "${OUTPUT}" previous)
  if(previous STREQUAL content)
    return()
  endif()
endif()
file(WRITE "${OUTPUT}" "${content}")
