#pragma once
// Pictures from Python: the live frame of a simulation, and re-rendering a run folder.

#include <filesystem>
#include <optional>
#include <string>

#include "python/src/py_simulation.h"
#include "render/gl_context.h"
#include "render/gl_drawer.h"

namespace auvsim::python {

// One GL context and drawer per simulation, remade when the frame size changes.
class LiveRenderer {
 public:
  LiveRenderer(int width, int height)
      : context_(CreateGlContext("osmesa")), drawer_(*context_, width, height, 0) {}
  GlContext& context() { return *context_; }
  GlDrawer& drawer() { return drawer_; }

 private:
  std::unique_ptr<GlContext> context_;
  GlDrawer drawer_;
};

// (H, W, 3) uint8 of the simulation now, drawn by the render room's scene and GL drawer from a
// run record built in memory from the live simulation (no files).
py::array_t<std::uint8_t> RenderFrame(PySimulation& sim, std::optional<int> width,
                                      std::optional<int> height, std::optional<std::string> camera);
// RenderRunDirectory with the world's settings; returns the report as a dict.
py::dict RenderRun(const std::filesystem::path& dir, const World& world, bool frames = true,
                   bool video = true, bool plots = true);

}  // namespace auvsim::python
