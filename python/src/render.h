#pragma once
// Pictures from Python: the live frame of a simulation, and re-rendering a run folder.

#include <filesystem>
#include <optional>
#include <string>

#include "python/src/py_simulation.h"
#include "render/gl_context.h"
#include "render/gl_drawer.h"

namespace auvsim::python {

// One GL context and drawer per simulation, remade when the frame size or the requested
// backend changes. `backend` is render.backend's value ("auto" prefers EGL and falls back to
// OSMesa, as `auvsim run` does).
class LiveRenderer {
 public:
  LiveRenderer(int width, int height, const std::string& backend)
      : requested_(backend),
        context_(CreateGlContext(backend)),
        drawer_(*context_, width, height, 0) {}
  GlContext& context() { return *context_; }
  GlDrawer& drawer() { return drawer_; }
  const std::string& requested() const { return requested_; }

 private:
  std::string requested_;
  std::unique_ptr<GlContext> context_;
  GlDrawer drawer_;
};

// (H, W, 3) uint8 of the simulation now, drawn by the render room's scene and GL drawer from a
// run record built in memory from the live simulation (no files).
// `backend` overrides render.backend; an unknown or unavailable one raises RenderError.
py::array_t<std::uint8_t> RenderFrame(PySimulation& sim, std::optional<int> width,
                                      std::optional<int> height, std::optional<std::string> camera,
                                      std::optional<std::string> backend);
// RenderRunDirectory with the world's settings (`backend` overrides render.backend); returns the
// report as a dict.
py::dict RenderRun(const std::filesystem::path& dir, const World& world, bool frames = true,
                   bool video = true, bool plots = true,
                   std::optional<std::string> backend = std::nullopt);

}  // namespace auvsim::python
