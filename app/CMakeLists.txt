# app/: the `auvsim` command-line program and the wiring over the library rooms (controller
# factory, run folder, render after run), like MuJoCo's simulate/ over its library.
file(GLOB app_sources CONFIGURE_DEPENDS *.cc)
list(FILTER app_sources EXCLUDE REGEX ".*/main\\.cc$")
add_library(auvsim_app STATIC ${app_sources})
target_link_libraries(auvsim_app PUBLIC auvsim_engine auvsim_control auvsim_render auvsim_sweep Threads::Threads)

add_executable(auvsim main.cc)
target_link_libraries(auvsim PRIVATE auvsim_app)
set_target_properties(auvsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
