# tests/app: the programs and what they read and write, a folder for each folder of src/app.
# tests/app/data holds old state files that the state file's tests load.
add_subdirectory(cli)
add_subdirectory(files)
add_subdirectory(calc)
add_subdirectory(web)
if(ROTLAB_BUILD_GUI)
  add_subdirectory(hosts)
  add_subdirectory(capture)
  add_subdirectory(window)
endif()
