# sweep/: many runs from one sweep file. Expansion into a manifest validated against the base
# world, the sweep folder and its run states, the executors (a local process pool of `auvsim run`
# children; Slurm arrays) and the aggregation of the run folders into results and a report.
file(GLOB sweep_sources CONFIGURE_DEPENDS *.cc)
add_library(auvsim_sweep STATIC ${sweep_sources})
target_link_libraries(auvsim_sweep PUBLIC auvsim_engine auvsim_render)
