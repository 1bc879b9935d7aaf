cmake_minimum_required(VERSION 3.16)
project(prominent VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Prominent field, relief enhancement and prominent coloring on CGAL")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PROMINENT_BUILD_TESTS "Build the test suite" ON)
option(PROMINENT_BUILD_EXAMPLES "Build the examples" ON)
option(PROMINENT_BUILD_BENCHMARKS "Build the benchmarks" ON)

include(GNUInstallDirs)

find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
include(CGAL_Eigen3_support)
find_package(TBB QUIET)
include(CGAL_TBB_support)

# The header-only library: generic algorithms over any FaceListGraph.
add_library(prominent_headers INTERFACE)
add_library(prominent::prominent ALIAS prominent_headers)
set_target_properties(prominent_headers PROPERTIES EXPORT_NAME prominent)
target_include_directories(prominent_headers INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(prominent_headers INTERFACE cxx_std_17)
target_link_libraries(prominent_headers INTERFACE CGAL::CGAL CGAL::Eigen3_support)
if(TARGET CGAL::TBB_support)
  target_link_libraries(prominent_headers INTERFACE CGAL::TBB_support)
endif()

# Warnings are per target, never global.
add_library(prominent_warnings INTERFACE)
target_compile_options(prominent_warnings INTERFACE -Wall -Wextra)

add_subdirectory(src)

if(PROMINENT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()
if(PROMINENT_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(PROMINENT_BUILD_BENCHMARKS)
  add_subdirectory(benchmark)
endif()

# Installation: headers, the CLI and a package config for find_package(prominent).
install(DIRECTORY include/prominent DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS prominent_headers EXPORT prominentTargets)
install(EXPORT prominentTargets NAMESPACE prominent::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/prominent)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/prominentConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/prominentConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/prominent)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/prominentConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/prominentConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/prominentConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/prominent)
