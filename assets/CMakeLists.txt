# assets/: the deterministic mesh generator. Regenerate the committed meshes with
#   cmake --build BUILD --target generate_assets && BUILD/assets/generate_assets assets
add_executable(generate_assets generator/generate_assets.cc)
target_link_libraries(generate_assets PRIVATE auvsim_engine)
