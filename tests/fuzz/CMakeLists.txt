# Fuzz targets for the state codec, the --input script reader, the CLI's value parsers (with
# the math they feed), the key-file reader, the demo loader, the page's link decoder and the option tables of
# capture and the window (options). Two
# builds use these sources:
#   ROTLAB_FUZZ=ON (clang, scripts/test.sh's build-fuzz/): libFuzzer binaries, and ctest tests
#     labelled `fuzz` that run each for ROTLAB_FUZZ_SECONDS on its seed corpus;
#   the normal and ASan builds: a replay driver per target that runs every file of the seed
#     corpus (and every regression case kept there) once, as an ordinary test.
set(ROTLAB_FUZZ_SECONDS 30 CACHE STRING "Seconds each fuzz test runs its target")
set(rotlab_fuzz_targets state_codec input_script cli_values options keys_csv demo web_link)
# capture's and the window's option tables, compiled in alone: their libraries draw with GL.
set(rotlab_fuzz_extra_options ${PROJECT_SOURCE_DIR}/src/app/capture/capture_options.cpp
    ${PROJECT_SOURCE_DIR}/src/app/window/window_options.cpp)

# The replay driver, compiled once for the seven replays.
if(NOT ROTLAB_FUZZ)
  add_library(rotlab_fuzz_replay_main OBJECT replay_main.cpp)
  target_link_libraries(rotlab_fuzz_replay_main PRIVATE rotlab_warnings)
endif()

foreach(name IN LISTS rotlab_fuzz_targets)
  set(seeds ${CMAKE_CURRENT_SOURCE_DIR}/${name})
  if(ROTLAB_FUZZ)
    set(target rotlab_fuzz_${name})
    add_executable(${target} fuzz_${name}.cpp ${rotlab_fuzz_extra_${name}})
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    # New inputs go to the build folder's corpus; the checked-in seeds are only read.
    set(corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus/${name})
    file(MAKE_DIRECTORY ${corpus})
    add_test(NAME fuzz.${name}
      COMMAND ${target} -max_total_time=${ROTLAB_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048
              -max_len=4096 -print_final_stats=1 -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/crash-${name}-
              ${corpus} ${seeds})
    math(EXPR limit "${ROTLAB_FUZZ_SECONDS} * 3 + 60")
    set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT ${limit})
  else()
    set(target rotlab_fuzz_replay_${name})
    add_executable(${target} fuzz_${name}.cpp ${rotlab_fuzz_extra_${name}})
    target_link_libraries(${target} PRIVATE rotlab_fuzz_replay_main)
    add_test(NAME FuzzCorpus.${name} COMMAND ${target} ${seeds})
  endif()
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE rotlab_files rotlab_warnings)
endforeach()
