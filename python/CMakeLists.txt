# `import prominent`: the extension prominent._prominent (one translation unit, src/python/) over the
# static library's position-independent objects, and the package's Python files, gathered in
# build/python/prominent; its pytest suite runs through ctest. Built by default when pybind11 and the
# Python headers are found (Debian: pybind11-dev python3-dev python3-numpy), skipped otherwise.
option(PROMINENT_BUILD_PYTHON "Build the Python module when pybind11 is found" ON)
if(NOT PROMINENT_BUILD_PYTHON)
  return()
endif()
# Debian's interpreter, the one its python3-numpy and python3-distributed are installed for
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "pybind11 not found: the Python module is not built (install pybind11-dev python3-dev)")
  return()
endif()
message(STATUS "Python module: pybind11 ${pybind11_VERSION}, ${Python_EXECUTABLE}")

set(package_dir ${PROJECT_BINARY_DIR}/python/prominent)
pybind11_add_module(prominent_python MODULE NO_EXTRAS ${PROJECT_SOURCE_DIR}/src/python/prominent_module.cpp)
set_target_properties(prominent_python PROPERTIES OUTPUT_NAME _prominent LIBRARY_OUTPUT_DIRECTORY ${package_dir})
target_link_libraries(prominent_python PRIVATE prominent::prominent prominent_warnings)

# The package's Python files, copied again whenever one changes (configure_file tracks its input).
file(GLOB package_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/prominent/*)
foreach(file ${package_files})
  get_filename_component(name ${file} NAME)
  configure_file(${file} ${package_dir}/${name} COPYONLY)
endforeach()

# Installed where Debian's python3 looks with PYTHONPATH=PREFIX/lib/python3/dist-packages.
set(PROMINENT_PYTHON_INSTALL_DIR lib/python3/dist-packages/prominent)
install(TARGETS prominent_python LIBRARY DESTINATION ${PROMINENT_PYTHON_INSTALL_DIR})
install(FILES ${package_files} DESTINATION ${PROMINENT_PYTHON_INSTALL_DIR})

if(PROMINENT_BUILD_TESTS)
  add_test(NAME python_tests
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_tests PROPERTIES TIMEOUT 300 ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PROMINENT_CLI=$<TARGET_FILE:prominent_cli>;PROMINENT_TEST_DATA_DIR=${PROJECT_SOURCE_DIR}/test/data;PROMINENT_BINARY_DIR=${PROJECT_BINARY_DIR};PROMINENT_CMAKE=${CMAKE_COMMAND}")
endif()
