# Google Benchmark timings and the quality runners; not built by default: `cmake --build build --target
# benchmarks` (or one tool by name, e.g. make_relief).
add_custom_target(benchmarks)

# Command-line tools (make_relief, quality runners): one program per tools/*.cpp.
file(GLOB tool_sources CONFIGURE_DEPENDS tools/*.cpp)
foreach(source ${tool_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  target_link_libraries(${name} PRIVATE prominent_synthetic prominent::prominent prominent_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
  target_precompile_headers(${name} REUSE_FROM prominent_pch)
  add_dependencies(benchmarks ${name})
endforeach()

find_package(benchmark QUIET)
file(GLOB benchmark_sources CONFIGURE_DEPENDS bench_*.cpp)
if(benchmark_FOUND AND benchmark_sources)
  add_executable(prominent_benchmark ${benchmark_sources})
  target_include_directories(prominent_benchmark PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
  set_target_properties(prominent_benchmark PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  target_link_libraries(prominent_benchmark PRIVATE prominent_synthetic prominent::prominent prominent_warnings
                        benchmark::benchmark)
  target_precompile_headers(prominent_benchmark REUSE_FROM prominent_pch)
  add_dependencies(benchmarks prominent_benchmark)
endif()
