#include "render/gl_drawer.h"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>
#include <stb_easy_font.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>
#include <vector>

namespace auvsim {
namespace {

using Mat4f = Eigen::Matrix4f;

// World space in every shader is NED (z down); the view matrix is the only NED -> GL step.
constexpr const char* kMeshVertexShader = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_model;
uniform mat3 u_normal_matrix;
uniform mat4 u_view_projection;
out vec3 v_world;
out vec3 v_normal;
void main() {
  vec4 world = u_model * vec4(a_position, 1.0);
  v_world = world.xyz;
  v_normal = u_normal_matrix * a_normal;
  gl_Position = u_view_projection * world;
}
)";

constexpr const char* kMeshFragmentShader = R"(#version 330 core
in vec3 v_world;
in vec3 v_normal;
uniform vec4 u_color;
uniform int u_material;  // 0 lit, 1 seabed, 2 shell, 3 unlit line
uniform vec3 u_eye;
uniform float u_fog_start;
uniform float u_fog_density;
uniform vec3 u_water_shallow;
uniform vec3 u_water_deep;
out vec4 frag_color;

const float kWaterDepthScale = 40.0;             // m over which the water colour darkens
const vec3 kSunAttenuation = vec3(0.09, 0.035, 0.02);  // 1/m, red fades first
const vec3 kToSun = normalize(vec3(0.35, 0.25, -1.0));  // NED: from above

vec3 WaterColor(float depth) {
  return mix(u_water_shallow, u_water_deep, 1.0 - exp(-max(depth, 0.0) / kWaterDepthScale));
}

void main() {
  vec3 albedo = u_color.rgb;
  float light = 1.0;
  if (u_material != 3) {
    vec3 n = normalize(v_normal);
    if (!gl_FrontFacing) n = -n;
    light = 0.32 + 0.68 * max(dot(n, kToSun), 0.0);
  }
  if (u_material == 1) {
    // 5 m grid on the seabed: the only motion cue in open water
    vec2 cell = abs(fract(v_world.xy / 5.0) - 0.5);
    float edge = 0.5 - max(cell.x, cell.y);
    albedo *= mix(0.7, 1.0, smoothstep(0.0, 0.03, edge));
  }
  float depth = max(v_world.z, 0.0);
  vec3 color = albedo * light * mix(vec3(1.0), exp(-depth * kSunAttenuation), 0.75);
  float distance = max(length(v_world - u_eye) - u_fog_start, 0.0);
  float fog = 1.0 - exp(-u_fog_density * distance);
  // Fog towards the water colour at the camera, which is also the background: distant
  // geometry (the seabed's edge) dissolves instead of drawing a horizon line.
  frag_color = vec4(mix(color, WaterColor(u_eye.z), fog), u_color.a);
}
)";

constexpr const char* kOverlayVertexShader = R"(#version 330 core
layout(location = 0) in vec2 a_pixel;
uniform vec2 u_viewport;
void main() {
  gl_Position = vec4(2.0 * a_pixel.x / u_viewport.x - 1.0, 1.0 - 2.0 * a_pixel.y / u_viewport.y,
                     0.0, 1.0);
}
)";

constexpr const char* kOverlayFragmentShader = R"(#version 330 core
uniform vec4 u_color;
out vec4 frag_color;
void main() { frag_color = u_color; }
)";

const Vec3 kWaterShallow(0.10, 0.42, 0.58);
const Vec3 kWaterDeep(0.01, 0.07, 0.15);
constexpr double kFogDensity = 0.035;  // 1/m: ~30 m visibility
constexpr double kTopViewFogDensity = 0.004;

Vec3 WaterColor(double depth) {
  const double s = 1.0 - std::exp(-std::max(depth, 0.0) / 40.0);
  return kWaterShallow + s * (kWaterDeep - kWaterShallow);
}

GLuint CompileShader(GLenum type, const char* source) {
  const GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    glGetShaderInfoLog(shader, sizeof(log), nullptr, log);
    glDeleteShader(shader);
    throw GlContextError(std::string("GL shader compilation failed: ") + log);
  }
  return shader;
}

GLuint LinkProgram(const char* vertex, const char* fragment) {
  const GLuint vs = CompileShader(GL_VERTEX_SHADER, vertex);
  const GLuint fs = CompileShader(GL_FRAGMENT_SHADER, fragment);
  const GLuint program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    glGetProgramInfoLog(program, sizeof(log), nullptr, log);
    glDeleteProgram(program);
    throw GlContextError(std::string("GL program link failed: ") + log);
  }
  return program;
}

Mat4f LookAt(const Vec3& eye, const Vec3& target, const Vec3& up) {
  const Vec3 f = (target - eye).normalized();
  const Vec3 s = f.cross(up).normalized();
  const Vec3 u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m.cast<float>();
}

Mat4f Projection(const CameraView& camera, double aspect) {
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  const double n = camera.near_plane, f = camera.far_plane;
  if (camera.orthographic) {
    const double top = camera.ortho_half_height, right = top * aspect;
    p(0, 0) = 1.0 / right;
    p(1, 1) = 1.0 / top;
    p(2, 2) = -2.0 / (f - n);
    p(2, 3) = -(f + n) / (f - n);
    p(3, 3) = 1.0;
  } else {
    const double t = 1.0 / std::tan(0.5 * camera.fov_y);
    p(0, 0) = t / aspect;
    p(1, 1) = t;
    p(2, 2) = -(f + n) / (f - n);
    p(2, 3) = -2.0 * f * n / (f - n);
    p(3, 2) = -1.0;
  }
  return p.cast<float>();
}

struct GpuMesh {
  std::shared_ptr<const TriangleMesh> keep_alive;  // the cache key must not be reused
  GLuint vao = 0, vbo = 0, ebo = 0;
  GLsizei index_count = 0;
};

struct Framebuffer {
  GLuint fbo = 0, color = 0, depth = 0;
};

}  // namespace

struct GlDrawer::Impl {
  int width = 0, height = 0, samples = 0;
  Framebuffer render_target;   // multisampled when samples > 1
  Framebuffer resolve_target;  // single-sample copy read back when multisampling
  GLuint mesh_program = 0, overlay_program = 0;
  GLuint line_vao = 0, line_vbo = 0, overlay_vao = 0, overlay_vbo = 0;
  std::unordered_map<const TriangleMesh*, GpuMesh> meshes;
  std::vector<char> font_buffer = std::vector<char>(64 * 1024);
  std::vector<float> scratch;
  std::vector<std::uint8_t> readback;  // RGBA, bottom row first

  GLint Uniform(GLuint program, const char* name) const {
    return glGetUniformLocation(program, name);
  }

  Framebuffer MakeFramebuffer(int sample_count) const {
    Framebuffer fb;
    glGenFramebuffers(1, &fb.fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fb.fbo);
    glGenRenderbuffers(1, &fb.color);
    glBindRenderbuffer(GL_RENDERBUFFER, fb.color);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, sample_count, GL_RGBA8, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, fb.color);
    glGenRenderbuffers(1, &fb.depth);
    glBindRenderbuffer(GL_RENDERBUFFER, fb.depth);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, sample_count, GL_DEPTH24_STENCIL8, width,
                                     height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                              fb.depth);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
      throw GlContextError("GL framebuffer " + std::to_string(width) + "x" +
                           std::to_string(height) + " with " + std::to_string(sample_count) +
                           " samples is incomplete (status " + std::to_string(status) + ")");
    }
    return fb;
  }

  static void DeleteFramebuffer(Framebuffer* fb) {
    glDeleteRenderbuffers(1, &fb->color);
    glDeleteRenderbuffers(1, &fb->depth);
    glDeleteFramebuffers(1, &fb->fbo);
  }

  const GpuMesh& Upload(const std::shared_ptr<const TriangleMesh>& mesh) {
    auto it = meshes.find(mesh.get());
    if (it != meshes.end()) return it->second;
    // Area-weighted vertex normals: smooth on curved hulls; meshes that want sharp edges give
    // each face its own vertices.
    std::vector<Vec3> normals(mesh->vertices.size(), Vec3::Zero());
    for (const auto& t : mesh->triangles) {
      const Vec3 n = (mesh->vertices[t[1]] - mesh->vertices[t[0]])
                         .cross(mesh->vertices[t[2]] - mesh->vertices[t[0]]);
      for (int k : t) normals[k] += n;
    }
    std::vector<float> interleaved;
    interleaved.reserve(mesh->vertices.size() * 6);
    for (size_t i = 0; i < mesh->vertices.size(); ++i) {
      const Vec3 n = normals[i].norm() > 0 ? normals[i].normalized() : Vec3::UnitZ();
      for (int k = 0; k < 3; ++k) interleaved.push_back(static_cast<float>(mesh->vertices[i][k]));
      for (int k = 0; k < 3; ++k) interleaved.push_back(static_cast<float>(n[k]));
    }
    std::vector<GLuint> indices;
    indices.reserve(mesh->triangles.size() * 3);
    for (const auto& t : mesh->triangles) {
      for (int k : t) indices.push_back(static_cast<GLuint>(k));
    }
    GpuMesh gpu;
    gpu.keep_alive = mesh;
    gpu.index_count = static_cast<GLsizei>(indices.size());
    glGenVertexArrays(1, &gpu.vao);
    glBindVertexArray(gpu.vao);
    glGenBuffers(1, &gpu.vbo);
    glBindBuffer(GL_ARRAY_BUFFER, gpu.vbo);
    glBufferData(GL_ARRAY_BUFFER, interleaved.size() * sizeof(float), interleaved.data(),
                 GL_STATIC_DRAW);
    glGenBuffers(1, &gpu.ebo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gpu.ebo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, indices.size() * sizeof(GLuint), indices.data(),
                 GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                          reinterpret_cast<void*>(3 * sizeof(float)));
    glBindVertexArray(0);
    return meshes.emplace(mesh.get(), std::move(gpu)).first->second;
  }

  void DrawMesh(const SceneMesh& item) {
    const GpuMesh& gpu = Upload(item.mesh);
    const Mat4f model = item.pose.matrix().cast<float>();
    const Eigen::Matrix3f normal_matrix = item.pose.linear().inverse().transpose().cast<float>();
    glUniformMatrix4fv(Uniform(mesh_program, "u_model"), 1, GL_FALSE, model.data());
    glUniformMatrix3fv(Uniform(mesh_program, "u_normal_matrix"), 1, GL_FALSE, normal_matrix.data());
    glUniform4f(Uniform(mesh_program, "u_color"), item.color.r, item.color.g, item.color.b,
                item.color.a);
    glUniform1i(Uniform(mesh_program, "u_material"), static_cast<int>(item.material));
    glBindVertexArray(gpu.vao);
    glDrawElements(GL_TRIANGLES, gpu.index_count, GL_UNSIGNED_INT, nullptr);
  }

  void DrawLines(const std::vector<ScenePolyline>& lines) {
    const Mat4f identity = Mat4f::Identity();
    const Eigen::Matrix3f identity3 = Eigen::Matrix3f::Identity();
    glUniformMatrix4fv(Uniform(mesh_program, "u_model"), 1, GL_FALSE, identity.data());
    glUniformMatrix3fv(Uniform(mesh_program, "u_normal_matrix"), 1, GL_FALSE, identity3.data());
    glUniform1i(Uniform(mesh_program, "u_material"), 3);
    glBindVertexArray(line_vao);
    glBindBuffer(GL_ARRAY_BUFFER, line_vbo);
    for (const ScenePolyline& line : lines) {
      if (line.points.size() < 2) continue;
      scratch.clear();
      for (const Vec3& p : line.points) {
        for (int k = 0; k < 3; ++k) scratch.push_back(static_cast<float>(p[k]));
      }
      glBufferData(GL_ARRAY_BUFFER, scratch.size() * sizeof(float), scratch.data(), GL_STREAM_DRAW);
      glUniform4f(Uniform(mesh_program, "u_color"), line.color.r, line.color.g, line.color.b,
                  line.color.a);
      glLineWidth(line.width_px * std::max(1, height / 480));
      glDrawArrays(GL_LINE_STRIP, 0, static_cast<GLsizei>(line.points.size()));
    }
  }

  void DrawOverlay(const std::vector<OverlayLine>& lines, const std::vector<OverlayText>& items) {
    if (lines.empty() && items.empty()) return;
    // Overlay coordinates are in font units (one stb_easy_font pixel); scaled with the frame.
    const float scale = static_cast<float>(std::max(1, height / 240));
    glUseProgram(overlay_program);
    glUniform2f(Uniform(overlay_program, "u_viewport"), static_cast<float>(width),
                static_cast<float>(height));
    glBindVertexArray(overlay_vao);
    glBindBuffer(GL_ARRAY_BUFFER, overlay_vbo);
    // Uploads the 2-D points in `scratch` and draws them in `color`, or as the dark shadow copy.
    const auto draw_scratch = [&](GLenum mode, bool as_shadow, float shadow_alpha,
                                  const Color& color) {
      glBufferData(GL_ARRAY_BUFFER, scratch.size() * sizeof(float), scratch.data(), GL_STREAM_DRAW);
      if (as_shadow) {
        glUniform4f(Uniform(overlay_program, "u_color"), 0, 0, 0, shadow_alpha);
      } else {
        glUniform4f(Uniform(overlay_program, "u_color"), color.r, color.g, color.b, color.a);
      }
      glDrawArrays(mode, 0, static_cast<GLsizei>(scratch.size() / 2));
    };
    glLineWidth(scale);
    for (const OverlayLine& line : lines) {
      if (line.points.size() < 2) continue;
      for (const float shadow : {1.0f, 0.0f}) {  // a dark copy one pixel down-right, as text
        scratch.clear();
        for (const Eigen::Vector2d& p : line.points) {
          scratch.push_back(static_cast<float>(p.x()) * scale + shadow);
          scratch.push_back(static_cast<float>(p.y()) * scale + shadow);
        }
        draw_scratch(GL_LINE_STRIP, shadow > 0, 0.6f, line.color);
      }
    }
    for (const OverlayText& item : items) {
      std::string text = item.text;
      const int quads = stb_easy_font_print(0, 0, text.data(), nullptr, font_buffer.data(),
                                            static_cast<int>(font_buffer.size()));
      // Each stb vertex is x, y, z (floats) + RGBA bytes; expand quads to triangles.
      const auto* vertices = reinterpret_cast<const float*>(font_buffer.data());
      for (const float shadow : {1.0f, 0.0f}) {
        scratch.clear();
        for (int q = 0; q < quads; ++q) {
          for (int corner : {0, 1, 2, 0, 2, 3}) {
            const float* v = vertices + 4 * (4 * q + corner);
            scratch.push_back((item.x + v[0]) * scale + shadow);
            scratch.push_back((item.y + v[1]) * scale + shadow);
          }
        }
        draw_scratch(GL_TRIANGLES, shadow > 0, 0.8f, item.color);
      }
    }
  }
};

GlDrawer::GlDrawer(GlContext& context, int width, int height, int msaa_samples)
    : impl_(std::make_unique<Impl>()) {
  context.MakeCurrent();
  if (width < 1 || height < 1) {
    throw GlContextError("GL drawer: invalid frame size " + std::to_string(width) + "x" +
                         std::to_string(height));
  }
  Impl& d = *impl_;
  d.width = width;
  d.height = height;
  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  d.samples = msaa_samples > 1 ? std::min(msaa_samples, static_cast<int>(max_samples)) : 0;
  d.render_target = d.MakeFramebuffer(d.samples);
  if (d.samples > 1) d.resolve_target = d.MakeFramebuffer(0);
  d.mesh_program = LinkProgram(kMeshVertexShader, kMeshFragmentShader);
  d.overlay_program = LinkProgram(kOverlayVertexShader, kOverlayFragmentShader);

  glGenVertexArrays(1, &d.line_vao);
  glBindVertexArray(d.line_vao);
  glGenBuffers(1, &d.line_vbo);
  glBindBuffer(GL_ARRAY_BUFFER, d.line_vbo);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
  glVertexAttrib3f(1, 0, 0, -1);  // lines are unlit; the normal is unused
  glGenVertexArrays(1, &d.overlay_vao);
  glBindVertexArray(d.overlay_vao);
  glGenBuffers(1, &d.overlay_vbo);
  glBindBuffer(GL_ARRAY_BUFFER, d.overlay_vbo);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
  glBindVertexArray(0);
  if (const GLenum error = glGetError(); error != GL_NO_ERROR) {
    throw GlContextError("GL drawer set-up failed with GL error " + std::to_string(error));
  }
}

GlDrawer::~GlDrawer() {
  Impl& d = *impl_;
  for (auto& [key, gpu] : d.meshes) {
    glDeleteBuffers(1, &gpu.vbo);
    glDeleteBuffers(1, &gpu.ebo);
    glDeleteVertexArrays(1, &gpu.vao);
  }
  glDeleteBuffers(1, &d.line_vbo);
  glDeleteVertexArrays(1, &d.line_vao);
  glDeleteBuffers(1, &d.overlay_vbo);
  glDeleteVertexArrays(1, &d.overlay_vao);
  glDeleteProgram(d.mesh_program);
  glDeleteProgram(d.overlay_program);
  Impl::DeleteFramebuffer(&d.render_target);
  if (d.samples > 1) Impl::DeleteFramebuffer(&d.resolve_target);
}

int GlDrawer::width() const { return impl_->width; }
int GlDrawer::height() const { return impl_->height; }

void GlDrawer::Draw(const Scene& scene, const CameraView& camera) {
  Impl& d = *impl_;
  glBindFramebuffer(GL_FRAMEBUFFER, d.render_target.fbo);
  glViewport(0, 0, d.width, d.height);
  const Vec3 background = WaterColor(camera.eye.z());
  glClearColor(static_cast<float>(background.x()), static_cast<float>(background.y()),
               static_cast<float>(background.z()), 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);

  const double aspect = static_cast<double>(d.width) / d.height;
  const Mat4f view_projection =
      Projection(camera, aspect) * LookAt(camera.eye, camera.target, camera.up);
  // The top view looks from far above: fog starts at the top of the scene, not at the eye.
  const double fog_start =
      camera.orthographic
          ? std::max(0.0, (camera.target - camera.eye).norm() - 0.5 * scene.bounds.sizes().z())
          : 0.0;
  glUseProgram(d.mesh_program);
  glUniformMatrix4fv(d.Uniform(d.mesh_program, "u_view_projection"), 1, GL_FALSE,
                     view_projection.data());
  const Eigen::Vector3f eye = camera.eye.cast<float>();
  glUniform3f(d.Uniform(d.mesh_program, "u_eye"), eye.x(), eye.y(), eye.z());
  glUniform1f(d.Uniform(d.mesh_program, "u_fog_start"), static_cast<float>(fog_start));
  glUniform1f(d.Uniform(d.mesh_program, "u_fog_density"),
              static_cast<float>(camera.orthographic ? kTopViewFogDensity : kFogDensity));
  const Eigen::Vector3f shallow = kWaterShallow.cast<float>(), deep = kWaterDeep.cast<float>();
  glUniform3f(d.Uniform(d.mesh_program, "u_water_shallow"), shallow.x(), shallow.y(), shallow.z());
  glUniform3f(d.Uniform(d.mesh_program, "u_water_deep"), deep.x(), deep.y(), deep.z());

  std::vector<const SceneMesh*> translucent;
  for (const SceneMesh& item : scene.meshes) {
    if (item.material == Material::kShell) {
      translucent.push_back(&item);
    } else {
      d.DrawMesh(item);
    }
  }
  d.DrawLines(scene.lines);

  // Shells far to near, back faces then front faces, without writing depth.
  std::sort(translucent.begin(), translucent.end(), [&](const SceneMesh* a, const SceneMesh* b) {
    return (a->pose.translation() - camera.eye).squaredNorm() >
           (b->pose.translation() - camera.eye).squaredNorm();
  });
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  glEnable(GL_CULL_FACE);
  for (const SceneMesh* item : translucent) {
    glCullFace(GL_FRONT);
    d.DrawMesh(*item);
    glCullFace(GL_BACK);
    d.DrawMesh(*item);
  }
  glDisable(GL_CULL_FACE);
  glDepthMask(GL_TRUE);

  glDisable(GL_DEPTH_TEST);
  d.DrawOverlay(scene.overlay_lines, scene.overlay);
  glDisable(GL_BLEND);
  glBindVertexArray(0);

  if (d.samples > 1) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, d.render_target.fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, d.resolve_target.fbo);
    glBlitFramebuffer(0, 0, d.width, d.height, 0, 0, d.width, d.height, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
  }
  glFinish();
  if (const GLenum error = glGetError(); error != GL_NO_ERROR) {
    throw GlContextError("GL error " + std::to_string(error) + " while drawing");
  }
}

void GlDrawer::ReadPixels(Image* image) {
  Impl& d = *impl_;
  glBindFramebuffer(GL_READ_FRAMEBUFFER,
                    d.samples > 1 ? d.resolve_target.fbo : d.render_target.fbo);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  std::vector<std::uint8_t>& buffer = d.readback;
  buffer.resize(static_cast<size_t>(d.width) * d.height * 4);
  glReadPixels(0, 0, d.width, d.height, GL_RGBA, GL_UNSIGNED_BYTE, buffer.data());
  image->width = d.width;
  image->height = d.height;
  image->rgb.resize(static_cast<size_t>(d.width) * d.height * 3);
  // GL rows run bottom-up: this is the one place they are flipped.
  for (int y = 0; y < d.height; ++y) {
    const std::uint8_t* src = &buffer[static_cast<size_t>(d.height - 1 - y) * d.width * 4];
    std::uint8_t* dst = &image->rgb[static_cast<size_t>(y) * d.width * 3];
    for (int x = 0; x < d.width; ++x) {
      dst[3 * x] = src[4 * x];
      dst[3 * x + 1] = src[4 * x + 1];
      dst[3 * x + 2] = src[4 * x + 2];
    }
  }
}

}  // namespace auvsim
