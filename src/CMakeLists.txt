# Compiled code: mesh I/O and repair glue, the library instantiated for Surface_mesh, the CLI.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# One precompiled header for the heavy CGAL/Eigen includes, reused by every compiled target.
add_library(prominent_pch OBJECT pch.cpp)
target_link_libraries(prominent_pch PUBLIC prominent::prominent)
target_precompile_headers(prominent_pch PUBLIC pch.h)
set_target_properties(prominent_pch PROPERTIES POSITION_INDEPENDENT_CODE OFF)

file(GLOB io_sources CONFIGURE_DEPENDS io/*.cpp)
add_library(prominent_io STATIC ${io_sources})
add_library(prominent::io ALIAS prominent_io)
target_link_libraries(prominent_io PUBLIC prominent::prominent PRIVATE prominent_warnings nlohmann_json::nlohmann_json)
target_precompile_headers(prominent_io REUSE_FROM prominent_pch)

file(GLOB surface_mesh_sources CONFIGURE_DEPENDS surface_mesh/*.cpp)
add_library(prominent_surface_mesh STATIC ${surface_mesh_sources})
add_library(prominent::surface_mesh ALIAS prominent_surface_mesh)
target_link_libraries(prominent_surface_mesh PUBLIC prominent::prominent PRIVATE prominent_warnings)
target_precompile_headers(prominent_surface_mesh REUSE_FROM prominent_pch)

# The headless renderer: plain C++ over flat arrays (no CGAL), PNG through libpng.
find_package(PNG REQUIRED)
file(GLOB render_sources CONFIGURE_DEPENDS render/*.cpp)
add_library(prominent_render STATIC ${render_sources})
add_library(prominent::render ALIAS prominent_render)
target_include_directories(prominent_render PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_compile_features(prominent_render PUBLIC cxx_std_17)
target_link_libraries(prominent_render PRIVATE PNG::PNG prominent_warnings)
if(TARGET TBB::tbb)
  target_link_libraries(prominent_render PRIVATE TBB::tbb)
  target_compile_definitions(prominent_render PRIVATE PROMINENT_RENDER_WITH_TBB)
endif()

file(GLOB cli_sources CONFIGURE_DEPENDS cli/*.cpp)
add_executable(prominent_cli ${cli_sources})
set_target_properties(prominent_cli PROPERTIES OUTPUT_NAME prominent RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(prominent_cli PRIVATE prominent_io prominent_surface_mesh prominent_render prominent_warnings
                      CLI11::CLI11 nlohmann_json::nlohmann_json)
target_precompile_headers(prominent_cli REUSE_FROM prominent_pch)
install(TARGETS prominent_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
