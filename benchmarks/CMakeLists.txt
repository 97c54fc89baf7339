# Google Benchmark programs, one per module (Debian: libbenchmark-dev). Figures and the
# machine they came from go in docs/performance.md.
find_package(benchmark REQUIRED)

# gaitkin_add_benchmark(NAME src [LIBS lib...])
function(gaitkin_add_benchmark name src)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE benchmark::benchmark_main gaitkin::core ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE GAITKIN_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
  gaitkin_project_options(${name})
endfunction()

gaitkin_add_benchmark(bench_rotation bench_rotation.cpp)
gaitkin_add_benchmark(bench_c3d bench_c3d.cpp LIBS gaitkin::io)
gaitkin_add_benchmark(bench_plugin_gait bench_plugin_gait.cpp LIBS gaitkin::io)
gaitkin_add_benchmark(bench_kinect bench_kinect.cpp LIBS gaitkin::io)
gaitkin_add_benchmark(bench_signals bench_signals.cpp)
if(GAITKIN_HAVE_CERES)
  gaitkin_add_benchmark(bench_gom bench_gom.cpp LIBS gaitkin::gom gaitkin::io)
endif()

# Accuracy, not speed: the table of docs/kinect.md ("Larger skeleton errors"), the IR tracker
# over seeds and skeleton errors on rendered walks (about 90 s for 24 seeds at three levels).
add_executable(kinect_tracking_sweep kinect_tracking_sweep.cpp)
target_link_libraries(kinect_tracking_sweep PRIVATE gaitkin::core)
gaitkin_project_options(kinect_tracking_sweep)

# Accuracy programs, not speed: they print docs/gom.md's tables from the synthetic truth. The
# smoother's tables ("Smoothing", about 20 s) and the smoother against a Rauch-Tung-Striebel
# smoother on an extended Kalman filter ("Against a Kalman smoother", about a minute).
if(GAITKIN_HAVE_CERES)
  foreach(_program gom_smooth_accuracy gom_rts_comparison)
    add_executable(${_program} ${_program}.cpp)
    target_link_libraries(${_program} PRIVATE gaitkin::gom gaitkin::io)
    target_include_directories(${_program} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
    target_compile_definitions(${_program}
                               PRIVATE GAITKIN_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
    gaitkin_project_options(${_program})
  endforeach()
endif()
