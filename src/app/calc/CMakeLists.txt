# rotlab_calc: `rotlab calc`, every number the window shows, from the command line: the
# requests, the motion commands (spline, arcball), their table of options, and the text and
# JSON printing.
add_library(rotlab_calc STATIC calc.cpp calc_cli.cpp calc_motion.cpp calc_output.cpp)
target_link_libraries(rotlab_calc PUBLIC rotlab_cli rotlab_files PRIVATE rotlab_warnings)
