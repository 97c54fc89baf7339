# The `gaitkin` command: one file per subcommand, each a thin layer over the public API, parsed
# by CLI11 (Debian: libcli11-dev, header-only; its imported target's headers are system headers).
find_package(CLI11 CONFIG REQUIRED)
# `gaitkin batch`'s database (Debian: libsqlite3-dev; CMake's FindSQLite3).
find_package(SQLite3 REQUIRED)

add_executable(gaitkin_cli
  main.cpp
  cli.cpp
  common.cpp
  manifest.cpp
  cmd_agree.cpp
  cmd_angles.cpp
  cmd_batch.cpp
  cmd_convert.cpp
  cmd_cycles.cpp
  cmd_events.cpp
  cmd_filter.cpp
  cmd_info.cpp
  cmd_kinect.cpp
  cmd_norms.cpp
  cmd_plates.cpp
  cmd_report.cpp
)
# The subcommands include the same headers: compiled in unity batches the command builds in
# about half the CPU time of one translation unit per file (docs/performance.md).
set_target_properties(gaitkin_cli PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 6
                                             OUTPUT_NAME gaitkin)
# core and io only: never Ceres (gaitkin::gaitkin would bring gaitkin::gom and its libraries).
target_link_libraries(gaitkin_cli PRIVATE gaitkin::core gaitkin::io CLI11::CLI11 SQLite::SQLite3
                                          Threads::Threads)
target_include_directories(gaitkin_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gaitkin_project_options(gaitkin_cli)

# --method gom|segment: a module the executable dlopen()s only for that path (gom_module.cpp),
# next to the executable in the build tree, in <libdir>/gaitkin/ when installed.
if(GAITKIN_HAVE_CERES)
  add_library(gaitkin_cli_gom MODULE cmd_angles_gom.cpp common.cpp)
  set_target_properties(gaitkin_cli_gom PROPERTIES
    PREFIX "" OUTPUT_NAME gaitkin-gom
    LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}"
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
    UNITY_BUILD ON)
  target_link_libraries(gaitkin_cli_gom PRIVATE gaitkin::core gaitkin::io gaitkin::gom)
  target_include_directories(gaitkin_cli_gom PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  gaitkin_project_options(gaitkin_cli_gom)

  target_sources(gaitkin_cli PRIVATE gom_module.cpp)
  file(RELATIVE_PATH _gaitkin_module_dir "${CMAKE_INSTALL_FULL_BINDIR}"
       "${CMAKE_INSTALL_FULL_LIBDIR}/gaitkin")
  target_compile_definitions(gaitkin_cli PRIVATE GAITKIN_CLI_HAVE_GOM=1
                                                 GAITKIN_CLI_MODULE_DIR="${_gaitkin_module_dir}")
  target_link_libraries(gaitkin_cli PRIVATE ${CMAKE_DL_LIBS})
  # Building the command builds its module, so the tests and `gaitkin angles --method gom` work.
  add_dependencies(gaitkin_cli gaitkin_cli_gom)
endif()

# scripts/test.sh builds the command at -O1 (docs/performance.md, "The test run itself": half
# its -O3 compile time); scripts/demo.sh and an install keep the build type's flags.
if(GAITKIN_CLI_CXX_FLAGS)
  separate_arguments(_cli_flags UNIX_COMMAND "${GAITKIN_CLI_CXX_FLAGS}")
  target_compile_options(gaitkin_cli PRIVATE ${_cli_flags})
  if(TARGET gaitkin_cli_gom)
    target_compile_options(gaitkin_cli_gom PRIVATE ${_cli_flags})
  endif()
endif()

if(GAITKIN_INSTALL)
  install(TARGETS gaitkin_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  if(GAITKIN_HAVE_CERES)
    install(TARGETS gaitkin_cli_gom LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/gaitkin)
  endif()
endif()
