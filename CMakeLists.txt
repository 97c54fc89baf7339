cmake_minimum_required(VERSION 3.22)

project(gaitkin VERSION 0.1.0 LANGUAGES CXX)

# include/gaitkin/version.hpp carries the same version for C++ code; refuse to configure
# when the two disagree, so a release cannot ship with mismatched numbers.
file(READ "${CMAKE_CURRENT_SOURCE_DIR}/include/gaitkin/version.hpp" _gaitkin_version_hpp)
foreach(_part MAJOR MINOR PATCH)
  string(REGEX MATCH "GAITKIN_VERSION_${_part} ([0-9]+)" _ "${_gaitkin_version_hpp}")
  list(APPEND _gaitkin_header_version "${CMAKE_MATCH_1}")
endforeach()
list(JOIN _gaitkin_header_version "." _gaitkin_header_version)
if(NOT _gaitkin_header_version STREQUAL PROJECT_VERSION)
  message(FATAL_ERROR "version.hpp says ${_gaitkin_header_version}, project() says ${PROJECT_VERSION}")
endif()


set(GAITKIN_IS_TOP_LEVEL OFF)
if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  set(GAITKIN_IS_TOP_LEVEL ON)
endif()

option(GAITKIN_BUILD_TESTS "Build gaitkin's tests" ${GAITKIN_IS_TOP_LEVEL})
option(GAITKIN_BUILD_CLI "Build and install the gaitkin command" ${GAITKIN_IS_TOP_LEVEL})
option(GAITKIN_CLI_STATIC "Link the gaitkin command statically where the static libraries are there (faster start-up)" ON)
option(GAITKIN_BUILD_EXAMPLES "Build the example programs" ${GAITKIN_IS_TOP_LEVEL})
option(GAITKIN_BUILD_BENCHMARKS "Build the Google Benchmark programs" OFF)
set(GAITKIN_TEST_CXX_FLAGS "" CACHE STRING
    "Extra compile options for the test programs only, after the build type's (scripts/test.sh: -O1 in its Release pass)")
option(GAITKIN_BUILD_PYTHON
       "Build the gaitkin Python package (pybind11) when Python and pybind11 are found"
       ${GAITKIN_IS_TOP_LEVEL})
set(GAITKIN_PYTHON_CXX_FLAGS "" CACHE STRING
    "Extra compile options for the Python extension only (scripts/test.sh: -O1)")
set(GAITKIN_CLI_CXX_FLAGS "" CACHE STRING
    "Extra compile options for the gaitkin command only, after the build type's (scripts/test.sh: -O1; scripts/demo.sh clears it)")
option(GAITKIN_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)
option(GAITKIN_HEADER_CHECK "Compile every public header in a translation unit of its own" ${GAITKIN_IS_TOP_LEVEL})
option(GAITKIN_WERROR "Treat warnings as errors on gaitkin's own targets" ${GAITKIN_IS_TOP_LEVEL})
option(GAITKIN_INSTALL "Generate gaitkin's install rules" ON)
option(GAITKIN_SANITIZE "Sanitizer build: tests shrink their heaviest cases" OFF)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
include(cmake/gaitkin_options.cmake)

# ---- dependencies ---------------------------------------------------------
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres QUIET)
find_package(pugixml QUIET)
find_package(nlohmann_json 3 QUIET)
find_package(Threads REQUIRED)

if(NOT pugixml_FOUND)
  message(FATAL_ERROR "gaitkin::io needs pugixml (Debian: libpugixml-dev) to read Vicon .vsk files")
endif()
if(NOT nlohmann_json_FOUND)
  message(FATAL_ERROR "gaitkin::io needs nlohmann-json 3 (Debian: nlohmann-json3-dev) for JSON files")
endif()

# ---- targets --------------------------------------------------------------
add_library(gaitkin_core INTERFACE)
add_library(gaitkin::core ALIAS gaitkin_core)
set_target_properties(gaitkin_core PROPERTIES EXPORT_NAME core)
target_compile_features(gaitkin_core INTERFACE cxx_std_17)
target_include_directories(gaitkin_core INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(gaitkin_core INTERFACE Eigen3::Eigen)

add_library(gaitkin_io INTERFACE)
add_library(gaitkin::io ALIAS gaitkin_io)
set_target_properties(gaitkin_io PROPERTIES EXPORT_NAME io)
target_link_libraries(gaitkin_io INTERFACE gaitkin_core pugixml::pugixml nlohmann_json::nlohmann_json)

add_library(gaitkin_gaitkin INTERFACE)
add_library(gaitkin::gaitkin ALIAS gaitkin_gaitkin)
set_target_properties(gaitkin_gaitkin PROPERTIES EXPORT_NAME gaitkin)
target_link_libraries(gaitkin_gaitkin INTERFACE gaitkin_core gaitkin_io)

set(GAITKIN_HAVE_CERES OFF)
set(_gaitkin_export_targets gaitkin_core gaitkin_io gaitkin_gaitkin)
if(Ceres_FOUND)
  set(GAITKIN_HAVE_CERES ON)
  add_library(gaitkin_gom INTERFACE)
  add_library(gaitkin::gom ALIAS gaitkin_gom)
  set_target_properties(gaitkin_gom PROPERTIES EXPORT_NAME gom)
  target_link_libraries(gaitkin_gom INTERFACE gaitkin_core Ceres::ceres Threads::Threads)
  target_link_libraries(gaitkin_gaitkin INTERFACE gaitkin_gom)
  list(APPEND _gaitkin_export_targets gaitkin_gom)
  message(STATUS "gaitkin: Ceres ${Ceres_VERSION} found: gaitkin::gom (global optimisation) enabled")
else()
  message(STATUS "gaitkin: Ceres NOT found: gaitkin::gom and its tests are SKIPPED (core and io build as usual)")
endif()

# ---- install --------------------------------------------------------------
if(GAITKIN_INSTALL)
  set(GAITKIN_CMAKE_DIR "${CMAKE_INSTALL_DATADIR}/cmake/gaitkin")
  install(DIRECTORY include/gaitkin DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(TARGETS ${_gaitkin_export_targets} EXPORT gaitkinTargets)
  install(EXPORT gaitkinTargets NAMESPACE gaitkin:: DESTINATION ${GAITKIN_CMAKE_DIR})
  configure_package_config_file(cmake/gaitkinConfig.cmake.in
    "${CMAKE_CURRENT_BINARY_DIR}/gaitkinConfig.cmake"
    INSTALL_DESTINATION ${GAITKIN_CMAKE_DIR})
  # Header-only: the package fits any architecture.
  write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/gaitkinConfigVersion.cmake"
    COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
  install(FILES "${CMAKE_CURRENT_BINARY_DIR}/gaitkinConfig.cmake"
                "${CMAKE_CURRENT_BINARY_DIR}/gaitkinConfigVersion.cmake"
          DESTINATION ${GAITKIN_CMAKE_DIR})
  install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/gaitkin)
endif()

# ---- the project's own programs ------------------------------------------
if(GAITKIN_BUILD_TESTS)
  enable_testing()  # before the examples, which register a test of their own
endif()
if(GAITKIN_BUILD_CLI)
  add_subdirectory(examples/cli)
endif()
if(GAITKIN_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(GAITKIN_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(GAITKIN_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(GAITKIN_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(GAITKIN_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
