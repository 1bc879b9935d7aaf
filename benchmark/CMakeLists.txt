# Synthetic reliefs with ground truth (independent of the library's algorithms), Google Benchmark
# timings and the quality runners.
file(GLOB synthetic_sources CONFIGURE_DEPENDS synthetic/*.cpp)
add_library(prominent_synthetic STATIC ${synthetic_sources})
target_include_directories(prominent_synthetic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(prominent_synthetic PUBLIC Eigen3::Eigen PRIVATE prominent_warnings)
target_compile_features(prominent_synthetic PUBLIC cxx_std_17)

# Command-line tools (make_relief, quality runners): one program per tools/*.cpp.
file(GLOB tool_sources CONFIGURE_DEPENDS tools/*.cpp)
foreach(source ${tool_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  target_link_libraries(${name} PRIVATE prominent_synthetic prominent_io prominent_surface_mesh prominent_render prominent_warnings)
  target_precompile_headers(${name} REUSE_FROM prominent_pch)
endforeach()

find_package(benchmark QUIET)
file(GLOB benchmark_sources CONFIGURE_DEPENDS bench_*.cpp)
if(benchmark_FOUND AND benchmark_sources)
  add_executable(prominent_benchmark ${benchmark_sources})
  set_target_properties(prominent_benchmark PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  target_link_libraries(prominent_benchmark PRIVATE prominent_synthetic prominent_io prominent_surface_mesh prominent_render
                        prominent_warnings benchmark::benchmark)
  target_precompile_headers(prominent_benchmark REUSE_FROM prominent_pch)
endif()
