# engine/: the ground. World spec (parse + validate), compiled world, plant, geometry, the run
# record and the one closed loop with the Controller interface. Includes only itself.

# The spec library stands alone (yaml-cpp only) so the fuzzer links it without physics.
file(GLOB spec_sources CONFIGURE_DEPENDS spec/*.cc)
add_library(auvsim_spec STATIC ${spec_sources})
target_include_directories(auvsim_spec PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(auvsim_spec PUBLIC Eigen3::Eigen auvsim::yamlcpp)

file(GLOB engine_sources CONFIGURE_DEPENDS
  world/*.cc plant/*.cc geometry/*.cc collision/*.cc record/*.cc sim/*.cc)
add_library(auvsim_engine STATIC ${engine_sources})
target_link_libraries(auvsim_engine PUBLIC auvsim_spec auvsim::bullet auvsim::fcl auvsim::assimp)
