# rotlab_files: every file format rotlab reads or writes, one a file: the state file and its
# codec, key files (CSV, TUM, EuRoC, KITTI), input scripts, the page's link, the demos (embedded
# from demos/), bounded reads, output files written all or nothing (and the temporaries a
# signal removes), and the run options the window and capture share (--state, --demo, --keys,
# --state-out: the files a run reads and writes).
add_library(rotlab_files STATIC
  bounded_read.cpp state_file.cpp keys_csv.cpp keys_layout.cpp input_script.cpp web_link.cpp
  demo.cpp output_files.cpp temporary_files.cpp output_format.cpp run_options.cpp)
target_link_libraries(rotlab_files
  PUBLIC rotlab_sandbox rotlab_cli nlohmann_json::nlohmann_json
  PRIVATE rotlab_warnings)
rotlab_embed_text(rotlab_files demos ${PROJECT_SOURCE_DIR}/demos)
