# engine/: world spec (parse + validate), compiled world, plant, geometry, run loop, CLI.

# The spec library stands alone (yaml-cpp only) so the fuzzer links it without physics.
file(GLOB spec_sources CONFIGURE_DEPENDS spec/*.cc)
add_library(auvsim_spec STATIC ${spec_sources})
target_include_directories(auvsim_spec PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(auvsim_spec PUBLIC Eigen3::Eigen auvsim::yamlcpp)

file(GLOB engine_sources CONFIGURE_DEPENDS world/*.cc plant/*.cc geometry/*.cc)
add_library(auvsim_engine STATIC ${engine_sources})
target_link_libraries(auvsim_engine PUBLIC auvsim_spec auvsim::bullet auvsim::fcl auvsim::assimp)

# Run loop, outputs and CLI commands sit on top of every room.
file(GLOB run_sources CONFIGURE_DEPENDS run/*.cc cli/*.cc)
list(FILTER run_sources EXCLUDE REGEX ".*/cli/main\\.cc$")
add_library(auvsim_run STATIC ${run_sources})
target_link_libraries(auvsim_run PUBLIC auvsim_engine auvsim_control auvsim_render Threads::Threads)

add_executable(auvsim cli/main.cc)
target_link_libraries(auvsim PRIVATE auvsim_run)
set_target_properties(auvsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
