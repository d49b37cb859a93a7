# rotlab_capture: `rotlab capture`, the window's frames drawn headless to PNG and the
# animations (animation/: WebP, GIF, MP4 through ffmpeg), with its options, captions and crops.
add_library(rotlab_capture STATIC
  capture.cpp capture_options.cpp
  animation/animation_writer.cpp animation/animation_pipeline.cpp
  animation/webp_writer.cpp animation/gif_writer.cpp animation/gif_lzw.cpp animation/mp4_writer.cpp)
target_link_libraries(rotlab_capture PUBLIC rotlab_ui rotlab_hosts rotlab_files PRIVATE rotlab_warnings)
# The animated formats: libwebp-dev, libgif-dev, libimagequant-dev.
pkg_check_modules(WEBPMUX REQUIRED IMPORTED_TARGET libwebpmux)
pkg_check_modules(IMAGEQUANT REQUIRED IMPORTED_TARGET imagequant)
find_library(ROTLAB_GIF_LIBRARY gif REQUIRED)
target_link_libraries(rotlab_capture PRIVATE PkgConfig::WEBPMUX PkgConfig::IMAGEQUANT ${ROTLAB_GIF_LIBRARY})
