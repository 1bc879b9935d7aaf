# libFuzzer targets (configured only with -DPROMINENT_BUILD_FUZZERS=ON, built by scripts/fuzz.sh; never part
# of the normal build or of CI). One target per reader, one for the repair of polygon soups, one for the
# command line.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
add_custom_target(fuzzers)

foreach(format ply off obj stl)
  add_executable(fuzz_read_${format} fuzz_read_mesh.cpp)
  target_compile_definitions(fuzz_read_${format} PRIVATE PROMINENT_FUZZ_EXTENSION=".${format}")
  list(APPEND fuzz_targets fuzz_read_${format})
endforeach()

add_executable(fuzz_repair_mesh fuzz_repair_mesh.cpp)
list(APPEND fuzz_targets fuzz_repair_mesh)

# The subcommands without main.cpp (the target has its own entry point), compiled as one unity source.
file(GLOB cli_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/cli/*.cpp)
list(FILTER cli_sources EXCLUDE REGEX "/main\\.cpp$")
# the viewer's assets as the CLI has them (src/CMakeLists.txt generates them at configure time), and
# cairo for `plate`
set(viewer_assets ${PROJECT_BINARY_DIR}/src/generated/viewer_assets.cpp)
set_source_files_properties(${viewer_assets} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(CAIRO QUIET IMPORTED_TARGET cairo)
endif()
add_executable(fuzz_cli_options fuzz_cli_options.cpp ${cli_sources} ${viewer_assets})
target_include_directories(fuzz_cli_options PRIVATE ${PROJECT_SOURCE_DIR}/src/cli ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fuzz_cli_options PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json)
if(CAIRO_FOUND)
  target_link_libraries(fuzz_cli_options PRIVATE PkgConfig::CAIRO)
  target_compile_definitions(fuzz_cli_options PRIVATE PROMINENT_WITH_CAIRO)
endif()
set_target_properties(fuzz_cli_options PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
list(APPEND fuzz_targets fuzz_cli_options)

foreach(target IN LISTS fuzz_targets)
  target_link_libraries(${target} PRIVATE prominent::prominent prominent_warnings)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin/fuzz)
  add_dependencies(fuzzers ${target})
endforeach()
