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
  cmd_angles_gom.cpp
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
# core and io only: never Ceres. The gom path (--method gom|segment) uses the analytic and
# per-segment solvers, whose headers do not include Ceres (only gom/residuals.hpp does, and
# the command does not include it), so gaitkin::gom and its libraries are not linked.
target_include_directories(gaitkin_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gaitkin_project_options(gaitkin_cli)

# Linked statically (as a static PIE) where the system has the static libraries (libc,
# libstdc++, pugixml, SQLite: Debian's -dev packages ship them): a process that loads no
# shared library starts in half the time (docs/performance.md, "Start-up"); nothing in the
# command needs the loader.
set(_gaitkin_cli_static OFF)
if(GAITKIN_CLI_STATIC)
  find_library(GAITKIN_PUGIXML_ARCHIVE NAMES libpugixml.a)
  find_library(GAITKIN_SQLITE3_ARCHIVE NAMES libsqlite3.a)
  # The probe links what the command links (both archives, a thread), as the command does, so
  # that an archive built without position-independent code falls back too.
  if(GAITKIN_PUGIXML_ARCHIVE AND GAITKIN_SQLITE3_ARCHIVE)
    include(CheckCXXSourceCompiles)
    set(CMAKE_REQUIRED_FLAGS -fPIE)
    set(CMAKE_REQUIRED_LINK_OPTIONS -static-pie)
    set(CMAKE_REQUIRED_LIBRARIES ${GAITKIN_PUGIXML_ARCHIVE} ${GAITKIN_SQLITE3_ARCHIVE}
                                 Threads::Threads ${CMAKE_DL_LIBS} m)
    check_cxx_source_compiles([=[
#include <pugixml.hpp>
#include <sqlite3.h>
#include <string>
#include <thread>
int main(int c, char**) {
  pugi::xml_document d;
  int n = 0;
  std::thread t([&] { n = static_cast<int>(std::to_string(c).size()); });
  t.join();
  return !d.load_string("<a/>") || sqlite3_libversion_number() <= 0 || n > 9;
}]=] GAITKIN_CAN_LINK_STATIC_PIE)
    unset(CMAKE_REQUIRED_FLAGS)
    unset(CMAKE_REQUIRED_LINK_OPTIONS)
    unset(CMAKE_REQUIRED_LIBRARIES)
  endif()
  if(GAITKIN_CAN_LINK_STATIC_PIE)
    set(_gaitkin_cli_static ON)
  else()
    message(STATUS "gaitkin: the gaitkin command is linked dynamically (libpugixml.a or "
                   "libsqlite3.a not found, or a static PIE of them, libc and libstdc++ does "
                   "not link)")
  endif()
endif()
if(_gaitkin_cli_static)
  # The header-only targets as they are; pugixml and SQLite (whose targets name the shared
  # libraries) as their archives, their headers being in the default include path.
  # -static-pie: a static executable that keeps address-space layout randomisation (the
  # command reads untrusted files); Debian's libraries are built position-independent.
  set_target_properties(gaitkin_cli PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_link_options(gaitkin_cli PRIVATE -static-pie)
  target_link_libraries(gaitkin_cli PRIVATE gaitkin::core nlohmann_json::nlohmann_json
                                            CLI11::CLI11 ${GAITKIN_PUGIXML_ARCHIVE}
                                            ${GAITKIN_SQLITE3_ARCHIVE} Threads::Threads
                                            ${CMAKE_DL_LIBS} m)
else()
  target_link_libraries(gaitkin_cli PRIVATE gaitkin::core gaitkin::io CLI11::CLI11
                                            SQLite::SQLite3 Threads::Threads)
endif()
set(GAITKIN_CLI_IS_STATIC ${_gaitkin_cli_static} PARENT_SCOPE)

# scripts/test.sh builds the command at -O1 (docs/performance.md, "The test run itself": half
# its -O3 compile time); scripts/demo.sh and an install keep the build type's flags.
if(GAITKIN_CLI_CXX_FLAGS)
  separate_arguments(_cli_flags UNIX_COMMAND "${GAITKIN_CLI_CXX_FLAGS}")
  target_compile_options(gaitkin_cli PRIVATE ${_cli_flags})
endif()

if(GAITKIN_INSTALL)
  install(TARGETS gaitkin_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
