# render/: GL contexts (EGL surfaceless, OSMesa), abstract scene, GL drawer, frames, video,
# plots, report pages. OSMesa links first: both dispatch through Mesa's shared glapi.
file(GLOB_RECURSE render_sources CONFIGURE_DEPENDS *.cc)
add_library(auvsim_render STATIC ${render_sources})
target_link_libraries(auvsim_render PUBLIC auvsim_engine auvsim::osmesa auvsim::egl auvsim::plplot
                                     PRIVATE ZLIB::ZLIB)
target_include_directories(auvsim_render SYSTEM PRIVATE /usr/include/stb)
