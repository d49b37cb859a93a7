# rotlab_cli: the option parser every program uses (a table of options), the values it reads
# (rotations, axes, numbers) and the limits every way into rotlab shares.
add_library(rotlab_cli STATIC options.cpp cli_args.cpp)
target_include_directories(rotlab_cli PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(rotlab_cli PUBLIC rotlab_math PRIVATE rotlab_warnings)
