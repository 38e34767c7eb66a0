#pragma once
// Draws an abstract Scene with OpenGL 3.3 core into a framebuffer object it owns, and reads the
// result back as an Image. Shaders: Lambert lighting with an underwater look (sunlight that fades
// and turns blue with depth, distance fog towards the water colour), translucent constraint
// shells, and an overlay of bitmap-font text and lines (the attitude indicator).

#include <memory>

#include "render/camera.h"
#include "render/gl_context.h"
#include "render/image.h"
#include "render/scene.h"

namespace auvsim {

class GlDrawer {
 public:
  // The context must be current on this thread and outlive the drawer. `msaa_samples` 0 or 1
  // disables multisampling. Throws GlContextError if the framebuffer or shaders fail.
  GlDrawer(GlContext& context, int width, int height, int msaa_samples = 4);
  ~GlDrawer();
  GlDrawer(const GlDrawer&) = delete;
  GlDrawer& operator=(const GlDrawer&) = delete;

  // Renders the scene and waits for the GL to finish (so timings separate draw from readback).
  void Draw(const Scene& scene, const CameraView& camera);
  // The last drawn frame, first row at the top.
  void ReadPixels(Image* image);

  int width() const;
  int height() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace auvsim
