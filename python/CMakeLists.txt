# The gaitkin Python package: a pybind11 extension (gaitkin._gaitkin, src/) on the library's
# headers and the package's Python files (gaitkin/), assembled in the build tree as
# <build>/python/gaitkin so that PYTHONPATH=<build>/python imports it; installed into the
# prefix's site-packages. docs/python.md.
find_package(Python3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG QUIET)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "gaitkin: the Python package is not built (needs python3-dev and pybind11-dev: "
                 "bash scripts/deps.sh installs them)")
  return()
endif()
message(STATUS "gaitkin: the Python package is built for ${Python3_EXECUTABLE} "
               "(Python ${Python3_VERSION}, pybind11 ${pybind11_VERSION})")

# NO_EXTRAS: no link-time optimisation and no stripping (pybind11's Release extras); the module
# keeps the build type's flags, plus GAITKIN_PYTHON_CXX_FLAGS (scripts/test.sh: -O1).
# Three translation units (they compile side by side): the trial, subjects, Plug-in-Gait,
# signals and statistics; gaitkin.kinect; gaitkin.gom, with Ceres only (as gaitkin::gom).
set(_py_sources src/gaitkin_python.cpp src/kinect.cpp)
if(GAITKIN_HAVE_CERES)
  list(APPEND _py_sources src/gom.cpp)
else()
  message(STATUS "gaitkin: the Python package is built without gaitkin.gom (Ceres not found)")
endif()
pybind11_add_module(gaitkin_python MODULE NO_EXTRAS ${_py_sources})
set_target_properties(gaitkin_python PROPERTIES
  OUTPUT_NAME _gaitkin
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/gaitkin")
target_link_libraries(gaitkin_python PRIVATE gaitkin::core gaitkin::io)
if(GAITKIN_HAVE_CERES)
  target_link_libraries(gaitkin_python PRIVATE gaitkin::gom)
  target_compile_definitions(gaitkin_python PRIVATE GAITKIN_PYTHON_GOM=1)
endif()
gaitkin_project_options(gaitkin_python)
if(GAITKIN_PYTHON_CXX_FLAGS)
  separate_arguments(_py_flags UNIX_COMMAND "${GAITKIN_PYTHON_CXX_FLAGS}")
  target_compile_options(gaitkin_python PRIVATE ${_py_flags})
endif()

set(_py_files gaitkin/__init__.py gaitkin/__init__.pyi gaitkin/gom.pyi gaitkin/kinect.pyi
              gaitkin/py.typed)
foreach(_f IN LISTS _py_files)
  configure_file(${_f} "${CMAKE_CURRENT_BINARY_DIR}/${_f}" COPYONLY)
endforeach()

set(GAITKIN_PYTHON_INSTALL_DIR
    "${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages"
    CACHE STRING "Where cmake --install puts the gaitkin package, relative to the prefix")
if(GAITKIN_INSTALL)
  install(TARGETS gaitkin_python LIBRARY DESTINATION "${GAITKIN_PYTHON_INSTALL_DIR}/gaitkin")
  install(FILES ${_py_files} DESTINATION "${GAITKIN_PYTHON_INSTALL_DIR}/gaitkin")
endif()

if(GAITKIN_BUILD_TESTS)
  execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import numpy, pytest"
                  RESULT_VARIABLE _py_test_deps OUTPUT_QUIET ERROR_QUIET)
  if(NOT _py_test_deps EQUAL 0)
    message(STATUS "gaitkin: the Python tests are not run (${Python3_EXECUTABLE} lacks numpy or "
                   "pytest: python3-numpy, python3-pytest)")
  else()
    set(_cli "")
    if(TARGET gaitkin_cli)
      set(_cli "$<TARGET_FILE:gaitkin_cli>")
    endif()
    add_test(NAME python_tests
      COMMAND "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider
              "${CMAKE_CURRENT_SOURCE_DIR}/tests")
    add_test(NAME example_python
      COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/examples/python/plugin_gait_example.py"
              "${PROJECT_SOURCE_DIR}/tests/data")
    set_tests_properties(example_python PROPERTIES
      ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}"
      PASS_REGULAR_EXPRESSION "largest RMSE [0-9.e-]+ deg over 78 components")
    set_tests_properties(python_tests PROPERTIES
      ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};GAITKIN_TEST_DATA_DIR=${PROJECT_SOURCE_DIR}/tests/data;GAITKIN_CLI=${_cli};GAITKIN_BUILD_DIR=${PROJECT_BINARY_DIR}"
      TIMEOUT 300)
    # gaitkin.kinect's tests track the synthetic recording the C++ end-to-end case writes
    # (<build>/tests/kinect_recording): that one case runs first, as a fixture (tests/ is
    # configured after this folder; add_test resolves the target name at generation).
    if(GAITKIN_BUILD_TESTS)
      add_test(NAME fixture_kinect_recording
        COMMAND test_ir_tracking "gaitkin kinect end to end*")
      set_tests_properties(fixture_kinect_recording PROPERTIES FIXTURES_SETUP kinect_recording)
      set_tests_properties(python_tests PROPERTIES FIXTURES_REQUIRED kinect_recording)
    endif()
  endif()
endif()
