# tests/app/capture/animation: the animated outputs of `rotlab capture` (WebP, GIF, MP4).

# The GIF writer's LZW (gif_lzw.h) against giflib's own encoder and decoder.
add_executable(rotlab_gif_lzw_tests gif_lzw_test.cpp)
target_link_libraries(rotlab_gif_lzw_tests
  PRIVATE rotlab_capture ${ROTLAB_GIF_LIBRARY} GTest::gtest_main rotlab_warnings)
rotlab_gtests(rotlab_gif_lzw_tests)

# The built `rotlab capture` writing each format, read back with Pillow (python3-pil),
# ImageMagick and ffprobe (scripts/install-deps.sh installs all three): frames against the PNG
# sequence, durations, loops, determinism, bad input. One ctest per unittest method, named by
# the property it checks.
set(ROTLAB_ANIMATION_TEST /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/capture_animation_test.py
  $<TARGET_FILE:rotlab>)
foreach(case
    Animation.test_webp_frames_equal_the_png_sequence_exactly
    Animation.test_gif_frames_equal_the_png_sequence_within_the_stated_error
    Animation.test_gif_has_one_global_palette_and_no_local_ones
    Animation.test_gif_loop_count_is_what_was_asked
    Animation.test_fps_sets_the_stored_duration_as_each_format_rounds_it
    Animation.test_webp_played_out_is_the_sequence_even_when_frames_repeat
    Animation.test_a_still_stretch_longer_than_a_webp_frame_plays_its_whole_time
    Animation.test_same_command_gives_byte_identical_files
    Animation.test_imagemagick_identify_reads_the_frames
    Animation.test_mp4_has_the_frames_and_rate_asked
    BadInput.test_every_bad_animation_option_is_one_line_exit_2_and_no_file
    BadInput.test_unwritable_path
    BadInput.test_gif_beyond_its_memory_maximum_is_refused_before_rendering
    BadInput.test_mp4_without_ffmpeg_names_it
    BadInput.test_mp4_onto_a_full_disk_is_rotlabs_one_line_naming_the_path
    BadInput.test_a_failing_or_vanishing_ffmpeg_is_one_line_and_no_file
    )
  string(REGEX REPLACE "\\.test_" "." name "${case}")
  add_test(NAME capture_animation.${name} COMMAND ${ROTLAB_ANIMATION_TEST} ${case})
  set_tests_properties(capture_animation.${name} PROPERTIES ENVIRONMENT "${ROTLAB_OSMESA_TEST_ENV}")
endforeach()
