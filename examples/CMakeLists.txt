# Small applications, each with a top comment saying what it shows.
add_executable(synthetic_skeleton synthetic_skeleton.cpp)
target_link_libraries(synthetic_skeleton PRIVATE gaitkin::core)
gaitkin_project_options(synthetic_skeleton)
if(GAITKIN_BUILD_TESTS)
  # The demo's main job is also a test: it exits non-zero unless every angle comes back.
  add_test(NAME example_synthetic_skeleton COMMAND synthetic_skeleton --frames 50)
endif()
# The thesis's Eq. 3.2 against the exact inverse across the Kinect sensor (docs/kinect.md).
add_executable(camera_eq32_error camera_eq32_error.cpp)
target_link_libraries(camera_eq32_error PRIVATE gaitkin::core)
gaitkin_project_options(camera_eq32_error)
# Global optimisation on a synthetic trial with its model JSON (docs/gom.md).
if(GAITKIN_HAVE_CERES)
  add_executable(gom_synthetic gom_synthetic.cpp)
  target_link_libraries(gom_synthetic PRIVATE gaitkin::gom gaitkin::io)
  gaitkin_project_options(gom_synthetic)
  if(GAITKIN_BUILD_TESTS)
    # Clean trial: every coordinate's RMS error against the truth below 1e-4 (deg, mm).
    set(_gom_data "${PROJECT_SOURCE_DIR}/tests/data/synthetic/clean")
    add_test(NAME example_gom_synthetic
      COMMAND gom_synthetic ${_gom_data}/markers.csv ${_gom_data}/model.json
              -o ${CMAKE_CURRENT_BINARY_DIR}/gom_synthetic_clean.csv --threads 2
              --truth ${_gom_data}/truth.csv --max-rmse 1e-4)
  endif()
endif()
# The thesis's static wand test (Table 3.2 layout) on a simulated Kinect (docs/kinect.md).
add_executable(kinect_wand_test kinect_wand_test.cpp)
target_link_libraries(kinect_wand_test PRIVATE gaitkin::core)
gaitkin_project_options(kinect_wand_test)
if(GAITKIN_BUILD_TESTS)
  add_test(NAME example_kinect_wand_test COMMAND kinect_wand_test --repeats 3)
endif()
add_executable(kinect_render kinect_render.cpp)
target_link_libraries(kinect_render PRIVATE gaitkin::io)
gaitkin_project_options(kinect_render)
if(GAITKIN_BUILD_TESTS)
  # A short recording, then the same folder again: the second run must keep it (exit 1).
  set(_render_dir "${CMAKE_CURRENT_BINARY_DIR}/kinect_render_test")
  add_test(NAME example_kinect_render
    COMMAND kinect_render ${_render_dir} --frames 3 --skeleton-error 30 --occlude RKNE:1:2 --overwrite)
  add_test(NAME example_kinect_render_keeps COMMAND kinect_render ${_render_dir} --frames 3)
  set_tests_properties(example_kinect_render PROPERTIES FIXTURES_SETUP kinect_render_dir)
  set_tests_properties(example_kinect_render_keeps PROPERTIES WILL_FAIL TRUE
                       FIXTURES_REQUIRED kinect_render_dir)
endif()
