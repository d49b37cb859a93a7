# tests/render: the GL layer (src/render). Its drawing runs under OSMesa (no display).

# The pure CPU parts: geometry, images, PNG.
add_executable(rotlab_render_unit_tests geometry_test.cpp image_test.cpp)
target_link_libraries(rotlab_render_unit_tests PRIVATE rotlab_render GTest::gtest_main rotlab_warnings)
rotlab_gtests(rotlab_render_unit_tests)

# SceneRenderer drawing into an OSMesa buffer (app/hosts' offscreen host makes the context).
add_executable(rotlab_render_scene_tests scene_test.cpp)
target_link_libraries(rotlab_render_scene_tests
  PRIVATE rotlab_hosts rotlab_files rotlab_render rotlab_test_support GTest::gtest_main rotlab_warnings)
rotlab_gtests(rotlab_render_scene_tests COST 9 PROPERTIES ENVIRONMENT "${ROTLAB_OSMESA_TEST_ENV}")
