# A tiny project that uses gaitkin the way a user would: either the installed package
# (find_package) or the source tree (add_subdirectory).
cmake_minimum_required(VERSION 3.22)
project(gaitkin_consumer LANGUAGES CXX)

set(GAITKIN_CONSUMER_MODE "find_package" CACHE STRING "find_package or add_subdirectory")
if(GAITKIN_CONSUMER_MODE STREQUAL "add_subdirectory")
  add_subdirectory("${GAITKIN_SOURCE_DIR}" gaitkin EXCLUDE_FROM_ALL)
else()
  find_package(gaitkin 0.1 REQUIRED)
endif()

add_executable(consumer main.cpp)
target_compile_features(consumer PRIVATE cxx_std_17)
target_link_libraries(consumer PRIVATE gaitkin::gaitkin)
# The installed package's consumer includes the umbrella (every installed header must be
# there); the source tree's includes only what it uses (the header check compiles the
# umbrella already, and its 15 s are the test run's).
if(GAITKIN_CONSUMER_MODE STREQUAL "find_package")
  target_compile_definitions(consumer PRIVATE GAITKIN_CONSUMER_UMBRELLA=1)
endif()
