find_package(Catch2 2 REQUIRED)
include(Catch)

# Catch2's main() is compiled once and shared by every test program.
add_library(gaitkin_catch_main STATIC catch_main.cpp)
target_link_libraries(gaitkin_catch_main PUBLIC Catch2::Catch2)
target_compile_features(gaitkin_catch_main PUBLIC cxx_std_17)
# Catch2's own main, not gaitkin code: no optimisation and no sanitizer instrumentation (about
# 40 s of the sanitizer build's compile time); the tests themselves keep both.
target_compile_options(gaitkin_catch_main PRIVATE -O0 -fno-sanitize=all)

set(GAITKIN_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")

# gaitkin_add_test(NAME src... [LIBS lib...]): one Catch2 program, its cases found by ctest.
function(gaitkin_add_test name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE gaitkin_catch_main gaitkin::core ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    GAITKIN_TEST_DATA_DIR="${GAITKIN_TEST_DATA_DIR}"
    GAITKIN_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}")
  gaitkin_project_options(${name})
  if(GAITKIN_TEST_CXX_FLAGS)
    separate_arguments(_flags UNIX_COMMAND "${GAITKIN_TEST_CXX_FLAGS}")
    target_compile_options(${name} PRIVATE ${_flags})
  endif()
  catch_discover_tests(${name} TEST_PREFIX "${name}:" PROPERTIES TIMEOUT 300)
endfunction()

gaitkin_add_test(test_error test_error.cpp)
gaitkin_add_test(test_rigid_fit test_rigid_fit.cpp)
gaitkin_add_test(test_rotation test_rotation.cpp LIBS nlohmann_json::nlohmann_json)
gaitkin_add_test(test_trial test_trial.cpp)
gaitkin_add_test(test_io_subject_file test_io_subject_file.cpp LIBS gaitkin::io)
gaitkin_add_test(test_segment_frame test_segment_frame.cpp)
gaitkin_add_test(test_stats test_stats.cpp LIBS nlohmann_json::nlohmann_json)
gaitkin_add_test(test_filter test_filter.cpp LIBS nlohmann_json::nlohmann_json)
gaitkin_add_test(test_spline test_spline.cpp LIBS nlohmann_json::nlohmann_json)
gaitkin_add_test(test_agreement test_agreement.cpp)
gaitkin_add_test(test_io_c3d test_io_c3d.cpp LIBS gaitkin::io)
gaitkin_add_test(test_io_text test_io_text.cpp LIBS gaitkin::io)
gaitkin_add_test(test_subject test_subject.cpp LIBS gaitkin::io)
gaitkin_add_test(test_plugin_gait test_plugin_gait.cpp LIBS gaitkin::io)
gaitkin_add_test(test_upper_body test_upper_body.cpp LIBS gaitkin::io)
gaitkin_add_test(test_gap_fill test_gap_fill.cpp)
gaitkin_add_test(test_force_plates test_force_plates.cpp LIBS gaitkin::io nlohmann_json::nlohmann_json)
gaitkin_add_test(test_kinetics test_kinetics.cpp LIBS gaitkin::io)
gaitkin_add_test(test_events test_events.cpp LIBS gaitkin::io)
gaitkin_add_test(test_cycles test_cycles.cpp LIBS gaitkin::io)
gaitkin_add_test(test_svg test_svg.cpp LIBS gaitkin::io)
gaitkin_add_test(test_camera test_camera.cpp LIBS gaitkin::io)
gaitkin_add_test(test_kinect_skeleton test_kinect_skeleton.cpp LIBS gaitkin::io)
if(GAITKIN_BUILD_CLI)
  # One case runs `gaitkin angles --kinect-skeleton` on a skeleton.csv it writes.
  target_compile_definitions(test_kinect_skeleton PRIVATE GAITKIN_CLI_PATH="$<TARGET_FILE:gaitkin_cli>")
  add_dependencies(test_kinect_skeleton gaitkin_cli)
endif()
gaitkin_add_test(test_ir_tracking test_ir_tracking.cpp LIBS gaitkin::io)
if(GAITKIN_SANITIZE)
  # The sanitizer pass compiles at -O0 (scripts/test.sh: a third less compile time); the IR
  # tracker's image loops would then run for three minutes, so this one keeps -O1 (the last -O
  # wins).
  target_compile_options(test_ir_tracking PRIVATE -O1)
endif()
if(GAITKIN_BUILD_CLI)
  target_compile_definitions(test_ir_tracking PRIVATE GAITKIN_CLI_PATH="$<TARGET_FILE:gaitkin_cli>")
  add_dependencies(test_ir_tracking gaitkin_cli)
endif()
if(GAITKIN_HAVE_CERES)
  # The ceres::Jet instantiations of the rotations and of Plug-in-Gait: not in the sanitizer
  # build (50 s of its compile time), whose tests run the same templates on double; the Release
  # pass runs them.
  if(NOT GAITKIN_SANITIZE)
    gaitkin_add_test(test_rotation_jet test_rotation_jet.cpp LIBS gaitkin::gom)
    gaitkin_add_test(test_plugin_gait_jet test_plugin_gait_jet.cpp LIBS gaitkin::gom)
  endif()
  gaitkin_add_test(test_gom test_gom.cpp LIBS gaitkin::gom gaitkin::io)
  # The Plug-in-Gait model on gom: in the Release pass only (its sanitizer build cost 60 s of
  # CPU and 15 s of test time, and kept the run under 15 min by too little); the solver it
  # drives runs under the sanitizers in test_gom, the Plug-in-Gait kernel in test_plugin_gait.
  if(NOT GAITKIN_SANITIZE)
    gaitkin_add_test(test_gom_plugin_gait test_gom_plugin_gait.cpp LIBS gaitkin::gom gaitkin::io)
  endif()
endif()

# ---- every public header compiles and links on its own ----------------------
# One translation unit per header, compiled with -fkeep-inline-functions (every inline function
# of the header is emitted) and, for headers whose entry points are templates, a probe from
# header_probes/ that instantiates them; all linked into one program. A header that uses a
# function its own includes only declare fails to link. See header_probes/README.md.
if(GAITKIN_HEADER_CHECK)
  file(GLOB_RECURSE _headers RELATIVE "${PROJECT_SOURCE_DIR}/include"
       CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/include/gaitkin/*.hpp")
  set(_tus "")
  foreach(_h IN LISTS _headers)
    string(MAKE_C_IDENTIFIER "${_h}" _id)
    # gom/ headers need Ceres; skip them when it was not found.
    if(_h MATCHES "^gaitkin/gom[/.]" AND NOT GAITKIN_HAVE_CERES)
      continue()
    endif()
    # The core's folder umbrellas: gaitkin.hpp includes all four, and each header they list has
    # its own translation unit here, so gaitkin.hpp's covers them (17 s of compile time).
    if(_h MATCHES "^gaitkin/(pig|signal|stats|kinect)\\.hpp$")
      continue()
    endif()
    set(_probe "")
    set(_probe_file "${CMAKE_CURRENT_SOURCE_DIR}/header_probes/${_h}.inc")
    if(EXISTS "${_probe_file}")
      set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${_probe_file}")
      file(READ "${_probe_file}" _probe)
    endif()
    set(_tu "${CMAKE_CURRENT_BINARY_DIR}/header_check/${_id}.cpp")
    file(CONFIGURE OUTPUT "${_tu}" CONTENT "#include <${_h}>\n#include <${_h}>\n${_probe}\n")
    list(APPEND _tus "${_tu}")
    # Only for the core headers (not the umbrellas, whose headers are each checked here). Not
    # for io/: with every inline function of <filesystem> emitted, libstdc++ 12's
    # path::_List::type, which libstdc++.so does not export, is left undefined (a false alarm).
    # Not for gom/: emitting every inline function of Ceres costs a minute of the test run's
    # compile time, and gom's entry points are templates the tests instantiate and link.
    if(NOT _h MATCHES "^gaitkin/(io|gom)[/.]"
       AND NOT _h MATCHES "^gaitkin/(gaitkin|pig|signal|stats|kinect)\\.hpp$")
      set_source_files_properties("${_tu}" PROPERTIES COMPILE_OPTIONS "-fkeep-inline-functions")
    endif()
  endforeach()
  file(CONFIGURE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/header_check/main.cpp" CONTENT "int main() { return 0; }\n")
  add_executable(gaitkin_header_check ${_tus} "${CMAKE_CURRENT_BINARY_DIR}/header_check/main.cpp")
  target_link_libraries(gaitkin_header_check PRIVATE gaitkin::gaitkin)
  gaitkin_project_options(gaitkin_header_check)
  # A compile-and-link check only: no optimisation, so the 60-odd translation units build quickly.
  target_compile_options(gaitkin_header_check PRIVATE -O0)
  # -fkeep-inline-functions emits unused static helpers of the headers too.
  target_compile_options(gaitkin_header_check PRIVATE -Wno-unused-function)
endif()

# ---- integer scalars do not compile (deg_to_rad(90) would return 0) ---------
add_test(NAME compile_fail_integer_scalar
  COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER}
          -DSRC=${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/integer_scalar.cpp
          "-DINCLUDES=${PROJECT_SOURCE_DIR}/include;${EIGEN3_INCLUDE_DIR}" -DCASES=6
          -P ${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/run.cmake)

# ---- the include rules of docs/architecture.md ------------------------------
add_test(NAME include_rules COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.sh ${PROJECT_SOURCE_DIR})
# ... and the check itself fails on deliberately wrong includes (a test of the test).
add_test(NAME include_rules_selftest
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_includes_selftest.sh ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/include_rules_selftest)

# ---- the installed package is usable from another project ---------------
if(GAITKIN_INSTALL)
  add_test(NAME consumer_find_package
    COMMAND ${CMAKE_COMMAND}
      -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_work
      -DMODE=find_package
      -DGENERATOR=${CMAKE_GENERATOR}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
  add_test(NAME consumer_add_subdirectory
    COMMAND ${CMAKE_COMMAND}
      -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_subdir_work
      -DMODE=add_subdirectory
      -DGENERATOR=${CMAKE_GENERATOR}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
  set_tests_properties(consumer_find_package consumer_add_subdirectory PROPERTIES TIMEOUT 600)
endif()

# ---- the gaitkin command ---------------------------------------------------
if(GAITKIN_BUILD_CLI)
  add_test(NAME cli_convert_info
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_convert_info.sh $<TARGET_FILE:gaitkin_cli>
            ${GAITKIN_TEST_DATA_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_convert_info)
  add_test(NAME cli_agree
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_agree.sh $<TARGET_FILE:gaitkin_cli>
            ${GAITKIN_TEST_DATA_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_agree)
  add_test(NAME cli_angles
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_angles.sh $<TARGET_FILE:gaitkin_cli>
            ${GAITKIN_TEST_DATA_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_angles)
  if(GAITKIN_HAVE_CERES)
    add_test(NAME cli_angles_gom
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_angles_gom.sh $<TARGET_FILE:gaitkin_cli>
              ${GAITKIN_TEST_DATA_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_angles_gom)
  endif()
  add_test(NAME cli_plates
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_plates.sh $<TARGET_FILE:gaitkin_cli>
            ${GAITKIN_TEST_DATA_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_plates)
  add_test(NAME cli_signals
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_signals.sh $<TARGET_FILE:gaitkin_cli>
            ${GAITKIN_TEST_DATA_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_signals)
  add_test(NAME cli_parsing
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_parsing.sh $<TARGET_FILE:gaitkin_cli>
            ${GAITKIN_TEST_DATA_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_parsing)
  # The executable does not link Ceres; the same check finds it in the gom module.
  set(_gaitkin_cli_module "")
  if(GAITKIN_HAVE_CERES)
    set(_gaitkin_cli_module $<TARGET_FILE:gaitkin_cli_gom>)
  endif()
  add_test(NAME cli_no_ceres
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_no_ceres.sh $<TARGET_FILE:gaitkin_cli>
            ${_gaitkin_cli_module})
  set_tests_properties(cli_no_ceres PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  if(GAITKIN_INSTALL AND GAITKIN_HAVE_CERES)
    add_test(NAME cli_installed
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_installed.sh ${PROJECT_BINARY_DIR}
              ${GAITKIN_TEST_DATA_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_installed)
  endif()
endif()
