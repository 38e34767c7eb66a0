# Benchmarks (Google Benchmark): figures for the closing notes, never asserted in tests.
file(GLOB bench_sources CONFIGURE_DEPENDS *_bench.cc)
foreach(source IN LISTS bench_sources)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE auvsim_control auvsim_render auvsim_sweep benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE AUVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    AUVSIM_BINARY_DIR="${PROJECT_BINARY_DIR}")
endforeach()
