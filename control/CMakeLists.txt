# control/: prediction models, MPC on Ipopt, GP regression, GP-MPC, obstacle constraints, the
# OMPL route planner.
file(GLOB_RECURSE control_sources CONFIGURE_DEPENDS *.cc)
add_library(auvsim_control STATIC ${control_sources})
target_link_libraries(auvsim_control PUBLIC auvsim_engine auvsim::ipopt auvsim::ompl)
