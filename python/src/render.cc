// sim.render(), auvsim.render_run(dir) and auvsim.plot_runs(dirs, out).

#include "python/src/render.h"

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "engine/record/run_record.h"
#include "engine/record/run_schema.h"
#include "engine/spec/load_world.h"
#include "render/camera.h"
#include "render/gl_context.h"
#include "render/gl_drawer.h"
#include "render/plots.h"
#include "render/render_run.h"
#include "render/scene.h"

namespace auvsim::python {

PySimulation::~PySimulation() = default;  // here, where LiveRenderer is complete

namespace {

// The run so far as RunRecord: every trajectory row, plus a row for now when the last output
// row is older; the last plan and constraints; obstacles where they are now.
RunRecord RecordOf(const Simulation& sim) {
  const TrajectoryTable& table = sim.trajectory();
  const int inputs = sim.num_inputs();
  const bool has_reference = sim.world().reference.active();
  const int clearance_column = 1 + 12 + inputs;
  RunRecord record;
  TrajectoryRecord& tr = record.trajectory;
  for (std::string_view name : run_schema::InputColumns(inputs == 6))
    tr.input_names.emplace_back(name);
  const auto add_row = [&](double t, const VehicleState& s, const Eigen::VectorXd& u, double c) {
    tr.t.push_back(t);
    tr.states.push_back(s);
    tr.inputs.push_back(u);
    tr.clearance.push_back(c);
    if (has_reference) tr.reference.push_back(sim.world().reference.Position(t));
  };
  for (size_t i = 0; i < table.rows(); ++i) {
    const double* row = table.Row(i);
    VehicleState s;
    s.position = Vec3(row[1], row[2], row[3]);
    s.euler = Vec3(row[4], row[5], row[6]);
    for (int k = 0; k < 6; ++k) s.nu[k] = row[7 + k];
    add_row(row[0], s, Eigen::Map<const Eigen::VectorXd>(row + 13, inputs), row[clearance_column]);
  }
  if (tr.t.empty() || tr.t.back() < sim.time()) {
    add_row(sim.time(), sim.state(), sim.actuators(), sim.clearance());
  }
  const ControlResult& last = sim.last_result();
  const double now = sim.time();
  if (!last.predicted_positions.empty())
    record.plan.push_back(PlanStep{now, last.predicted_positions});
  if (!last.constraints.empty()) {
    ConstraintStep step{now, {}};
    for (const ActiveConstraint& c : last.constraints) {
      step.shells.push_back(ConstraintShell{c.obstacle, c.cylinder ? "cylinder" : "ellipsoid",
                                            c.center, c.radii, c.orientation});
    }
    record.constraints.push_back(step);
  }
  for (const ObstacleState& o : sim.obstacles()) {
    record.obstacle_tracks[o.id] = ObstacleTrack{{now}, {o.position}};
  }
  return record;
}

}  // namespace

py::array_t<std::uint8_t> RenderFrame(PySimulation& s, std::optional<int> width,
                                      std::optional<int> height, std::optional<std::string> camera,
                                      std::optional<std::string> backend) {
  const World& world = *s.world()->world;
  const RenderSpec& spec = world.spec.render;
  const int w = width.value_or(spec.width), h = height.value_or(spec.height);
  if (w < 2 || h < 2 || w > 8192 || h > 8192) {
    throw py::value_error("render: frame size " + std::to_string(w) + "x" + std::to_string(h) +
                          " outside 2..8192");
  }
  CameraSettings settings{camera.value_or(spec.camera), spec.camera_position, spec.camera_target};
  CheckCameraMode(settings.mode);  // std::invalid_argument -> ValueError
  const std::string requested = backend.value_or(spec.backend);
  std::unique_ptr<LiveRenderer>& renderer = s.renderer();
  if (!renderer || renderer->drawer().width() != w || renderer->drawer().height() != h ||
      renderer->requested() != requested) {
    renderer.reset();
    renderer = std::make_unique<LiveRenderer>(w, h, requested);
  }
  Image image;
  {
    py::gil_scoped_release release;
    renderer->context().MakeCurrent();
    const RunRecord record = RecordOf(s.sim());
    const SceneBuilder builder(world, record);
    const Scene scene = builder.Build(s.sim().time());
    renderer->drawer().Draw(scene, MakeCameraView(settings, scene, static_cast<double>(w) / h));
    renderer->drawer().ReadPixels(&image);
  }
  py::array_t<std::uint8_t> out({image.height, image.width, 3});
  std::copy(image.rgb.begin(), image.rgb.end(), out.mutable_data());
  return out;
}

py::dict RenderRun(const std::filesystem::path& dir, const World& world, bool frames, bool video,
                   bool plots, std::optional<std::string> backend) {
  RenderOptions options;
  options.backend = backend;
  options.frames = frames;
  options.video = video;
  options.plots = plots;
  RenderReport report;
  {
    py::gil_scoped_release release;
    report = RenderRunDirectory(dir, world, options);
  }
  py::dict d;
  d["frames"] = report.frames;
  d["width"] = report.width;
  d["height"] = report.height;
  d["fps"] = report.fps;
  d["seconds"] = report.seconds_total;
  d["video"] = report.video.empty() ? py::object(py::none()) : py::cast(report.video);
  d["plots"] = report.plots;
  d["warnings"] = report.warnings;
  d["gl_backend"] = report.gl_backend;
  d["gl_renderer"] = report.gl_renderer;
  return d;
}

void BindRender(py::module_& m) {
  py::register_exception<GlContextError>(m, "RenderError", PyExc_RuntimeError);
  m.def(
      "render_run",
      [](const std::filesystem::path& dir, bool frames, bool video, bool plots,
         std::optional<std::string> backend) {
        const World world = CompileWorld(LoadWorldFile(dir / run_schema::kResolvedWorldFile));
        return RenderRun(dir, world, frames, video, plots, backend);
      },
      py::arg("dir"), py::arg("frames") = true, py::arg("video") = true, py::arg("plots") = true,
      py::arg("backend") = py::none(),
      "Re-renders a finished run folder (frames/, video.mp4, plots/) as `auvsim render DIR`; "
      "`backend` (auto, egl, osmesa) overrides the world's render.backend. Returns the report "
      "(gl_backend: the backend used).");
  m.attr("RENDER_BACKENDS") = GlContextBackends();
  m.def(
      "plot_runs",
      [](const std::vector<std::filesystem::path>& dirs, const std::filesystem::path& out) {
        py::gil_scoped_release release;
        return PlotRuns(dirs, out);
      },
      py::arg("dirs"), py::arg("out"),
      "Comparison plots of several run folders (PLplot, as `auvsim plot`); returns the files.");
}

}  // namespace auvsim::python
