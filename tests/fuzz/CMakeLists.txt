# libFuzzer target for the world loader (YAML text -> validated spec). Configure with clang and
# -DAUVSIM_FUZZ=ON (scripts/fuzz.sh does it).
add_executable(world_loader_fuzz world_loader_fuzz.cc)
target_link_libraries(world_loader_fuzz PRIVATE auvsim_spec)
target_link_options(world_loader_fuzz PRIVATE -fsanitize=fuzzer)
