// auvsim.Simulation, auvsim.Plan (a controller's command with its plan and constraints),
// auvsim.Obstacle (an obstacle's state now) and auvsim.SimulationDone.

#include <chrono>
#include <cmath>
#include <filesystem>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "app/output_dir.h"
#include "engine/record/metrics.h"
#include "engine/sim/run_folder.h"
#include "python/src/py_simulation.h"
#include "python/src/render.h"

namespace auvsim::python {

PySimulation::PySimulation(WorldPtr world, std::optional<double> duration, bool stop_at_goal)
    : world_(std::move(world)) {
  if (duration && !(*duration > 0.0 && std::isfinite(*duration))) {
    throw py::value_error("Simulation: duration must be a positive number of seconds, got " +
                          std::to_string(*duration));
  }
  SimulationOptions options;
  options.duration = duration;
  options.stop_at_goal = stop_at_goal;
  sim_ = std::make_unique<Simulation>(*world_->world, nullptr, options);
}

void PySimulation::EnsureBuiltInController() {
  if (has_builtin_) return;
  sim_->SetController(MakeBuiltInController(*world_->world));
  has_builtin_ = true;
}

PySimulation::InUse::InUse(PySimulation& s, const std::string& what) : s_(s) {
  if (s.busy_.exchange(true)) {
    throw std::runtime_error(what +
                             ": this Simulation is being stepped by another thread; "
                             "use one Simulation per thread");
  }
}

void PySimulation::CheckNotDone(const char* what) const {
  if (!sim_->done()) return;
  const RunMetrics& m = sim_->metrics();
  throw SimulationDoneError(std::string(what) + ": the run is over (" + m.stop_reason + " at t = " +
                            std::to_string(sim_->time()) + " s); call reset() to start again");
}

namespace {

// A read-only numpy view of a state inside the simulation, kept valid by holding `owner`.
py::array LiveStateView(const VehicleState& state, py::object owner) {
  py::array_t<double> view({12}, {static_cast<py::ssize_t>(sizeof(double))}, state.position.data(),
                           owner);
  view.attr("setflags")(py::arg("write") = false);
  return view;
}

py::object MetricsDict(const RunMetrics& metrics) {
  return py::module_::import("json").attr("loads")(MetricsToJson(metrics));
}

py::array_t<double> PositionsArray(const std::vector<Vec3>& points) {
  py::array_t<double> a({static_cast<py::ssize_t>(points.size()), py::ssize_t{3}});
  double* o = a.mutable_data();
  for (const Vec3& p : points) o = std::copy_n(p.data(), 3, o);
  return a;
}

}  // namespace

void BindSimulation(py::module_& m) {
  static py::exception<SimulationDoneError> done_error(m, "SimulationDone", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const SimulationDoneError& e) {
      done_error(e.what());
    }
  });

  py::class_<ObstacleState>(m, "Obstacle", "One obstacle's state now (NED).")
      .def_readonly("id", &ObstacleState::id, "index in the world's obstacles")
      .def_property_readonly("kind",
                             [](const ObstacleState& o) {
                               switch (o.kind) {
                                 case ObstacleKind::kEllipsoid:
                                   return "ellipsoid";
                                 case ObstacleKind::kCylinder:
                                   return "cylinder";
                                 default:
                                   return "mesh";
                               }
                             })
      .def_property_readonly("position",
                             [](const ObstacleState& o) { return VectorToArray(o.position); })
      .def_property_readonly("velocity",
                             [](const ObstacleState& o) { return VectorToArray(o.velocity); })
      .def_readonly("moving", &ObstacleState::moving)
      .def("__repr__", [](const ObstacleState& o) {
        return "<auvsim.Obstacle " + std::to_string(o.id) + " at [" +
               std::to_string(o.position.x()) + ", " + std::to_string(o.position.y()) + ", " +
               std::to_string(o.position.z()) + "]>";
      });

  py::class_<ControlResult>(m, "Plan",
                            "A controller's output for one control period: the command, the "
                            "predicted CB positions and the obstacle constraints it imposed.")
      .def(py::init([](py::handle command, py::object positions) {
             ControlResult r;
             py::array_t<double, py::array::forcecast> c =
                 py::array_t<double, py::array::forcecast>::ensure(command);
             if (!c || c.ndim() != 1) throw py::value_error("Plan: command must be a 1-D array");
             r.command = VectorFromArray(c, c.shape(0), "Plan command");
             if (!positions.is_none()) {
               auto p = py::array_t<double, py::array::forcecast>::ensure(positions);
               if (!p || p.ndim() != 2 || p.shape(1) != 3) {
                 throw py::value_error("Plan: positions must have shape (stages, 3)");
               }
               auto v = p.unchecked<2>();
               for (py::ssize_t k = 0; k < v.shape(0); ++k) {
                 r.predicted_positions.emplace_back(v(k, 0), v(k, 1), v(k, 2));
               }
             }
             return r;
           }),
           py::arg("command"), py::arg("positions") = py::none(),
           "A user controller's plan, recorded in plan.csv when passed to Simulation.step.")
      .def_property_readonly("command",
                             [](const ControlResult& r) { return VectorToArray(r.command); })
      .def_property_readonly("model_input",
                             [](const ControlResult& r) { return VectorToArray(r.model_input); })
      .def_readonly("solve_failed", &ControlResult::solve_failed)
      .def_property_readonly(
          "positions", [](const ControlResult& r) { return PositionsArray(r.predicted_positions); },
          "Predicted CB positions, stage 0 (now) .. p: shape (p + 1, 3).")
      .def_property_readonly(
          "constraints",
          [](const ControlResult& r) {
            py::list out;
            for (const ActiveConstraint& c : r.constraints) {
              py::dict d;
              d["obstacle"] = c.obstacle;
              d["shape"] = c.cylinder ? "cylinder" : "ellipsoid";
              d["center"] = VectorToArray(c.center);
              d["radii"] = VectorToArray(c.radii);
              d["orientation"] = VectorToArray(Eigen::Vector4d(
                  c.orientation.w(), c.orientation.x(), c.orientation.y(), c.orientation.z()));
              out.append(d);
            }
            return out;
          },
          "Obstacle constraints as imposed (inflated): obstacle, shape, center, "
          "radii (semi-axes in the shell's frame; cylinders: radii[2] is half the height), "
          "orientation (unit quaternion w, x, y, z turning the shell's frame into NED).")
      .def("__repr__", [](const ControlResult& r) {
        return "<auvsim.Plan " + std::to_string(r.predicted_positions.size()) + " stages, " +
               std::to_string(r.constraints.size()) + " constraints" +
               (r.solve_failed ? ", solve failed>" : ">");
      });

  py::class_<PySimulation>(m, "Simulation",
                           "The closed loop of one world, stepped one control period at a time.")
      .def(py::init<WorldPtr, std::optional<double>, bool>(), py::arg("world"),
           py::arg("duration") = py::none(), py::arg("stop_at_goal") = true)
      .def(
          "reset",
          [](PySimulation& s, std::optional<unsigned> seed) {
            PySimulation::InUse in_use(s, "reset()");
            s.sim().Reset(seed.value_or(s.world()->world->spec.noise.seed));
            return StateToArray(s.sim().measured_state());
          },
          py::arg("seed") = py::none(),
          "Back to t = 0; the seed (default: the world's noise.seed) seeds the current process and "
          "the measurement noise as `auvsim run --seed`. Returns the measured state.")
      .def(
          "step",
          [](PySimulation& s, py::object command, const ControlResult* plan) {
            PySimulation::InUse in_use(s, "step()");
            if (command.is_none()) {
              s.EnsureBuiltInController();
              s.CheckNotDone("step()");
              py::gil_scoped_release release;
              s.sim().Step();
              return;
            }
            s.CheckNotDone("step(command)");
            ControlResult result = plan ? *plan : ControlResult();
            result.command = VectorFromArray(command, s.sim().num_inputs(), "step(command)");
            for (long k = 0; k < result.command.size(); ++k) {
              if (!std::isfinite(result.command[k])) {
                throw py::value_error("step(command): command[" + std::to_string(k) + "] is " +
                                      std::to_string(result.command[k]) +
                                      "; every input must be finite");
              }
            }
            py::gil_scoped_release release;
            s.sim().Step(result);
          },
          py::arg("command") = py::none(), py::arg("plan") = nullptr,
          "One control period. With a command (one value per input, clamped to the limits) the "
          "caller drives; with none, the world's built-in controller. `plan` (a Plan) is recorded "
          "in plan.csv / constraints.csv with the command.")
      .def(
          "advance",
          [](PySimulation& s, double seconds) {
            if (!(seconds >= 0.0) || !std::isfinite(seconds)) {
              throw py::value_error("advance(seconds): expected a finite number >= 0, got " +
                                    std::to_string(seconds));
            }
            PySimulation::InUse in_use(s, "advance()");
            s.EnsureBuiltInController();
            s.CheckNotDone("advance()");
            // Half a substep of slack so a period boundary reached up to rounding counts.
            const double target =
                s.sim().time() + seconds - 0.5 / s.world()->world->spec.physics.rate;
            // Slices of about 50 ms of wall time without the GIL; between them Ctrl-C gets
            // through as KeyboardInterrupt (the run stays consistent, between two periods).
            while (!s.sim().done() && s.sim().time() < target) {
              {
                py::gil_scoped_release release;
                const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(50);
                while (!s.sim().done() && s.sim().time() < target &&
                       std::chrono::steady_clock::now() < until) {
                  s.sim().Step();
                }
              }
              if (PyErr_CheckSignals() != 0) throw py::error_already_set();
            }
          },
          py::arg("seconds"),
          "Steps the world's built-in controller for `seconds` of simulated time.")
      .def(
          "interrupt",
          [](PySimulation& s) {
            PySimulation::InUse in_use(s, "interrupt()");
            s.sim().Interrupt();
          },
          "Ends the run now (stop_reason 'interrupted').")
      .def(
          "fault",
          [](PySimulation& s, const std::string& what) {
            PySimulation::InUse in_use(s, "fault()");
            s.sim().Fault(what);
          },
          py::arg("message"), "Ends the run now as a fault (stop_reason 'fault').")
      .def(
          "finish",
          [](PySimulation& s) {
            PySimulation::InUse in_use(s, "finish()");
            return MetricsDict(s.sim().Finish());
          },
          "Ends the run and returns the final metrics (clearance, saturation, expectations).")
      .def(
          "write_run",
          [](PySimulation& s, const std::filesystem::path& dir, bool render) -> py::object {
            PySimulation::InUse in_use(s, "write_run()");
            PrepareOutputDirectory(dir);
            if (s.sim().done()) s.sim().Finish();
            WriteRunFolder(s.sim(), dir);
            if (!render) return py::none();
            return RenderRun(dir, *s.world()->world);
          },
          py::arg("dir"), py::arg("render") = false,
          "Writes the run folder `auvsim run` writes (metrics so far if the run is not over); "
          "render=True also writes frames, video and plots and returns the render report.")
      .def_property_readonly("world", [](const PySimulation& s) { return s.world(); })
      .def_property_readonly("time", [](const PySimulation& s) { return s.sim().time(); })
      .def_property_readonly("duration", [](const PySimulation& s) { return s.sim().duration(); })
      .def_property_readonly(
          "control_period",
          [](const PySimulation& s) { return s.world()->world->spec.controller.period; })
      .def_property_readonly("num_inputs",
                             [](const PySimulation& s) { return s.sim().num_inputs(); })
      .def_property_readonly("done", [](const PySimulation& s) { return s.sim().done(); })
      .def_property_readonly("stop_reason",
                             [](const PySimulation& s) -> py::object {
                               if (!s.sim().done()) return py::none();
                               return py::str(s.sim().metrics().stop_reason);
                             })
      .def_property_readonly(
          "state",
          [](py::object self) {
            return LiveStateView(self.cast<PySimulation&>().sim().state(), self);
          },
          "The true state, x y z phi theta psi u v w p q r: a read-only view that follows the "
          "simulation (copy() to keep a value).")
      .def_property_readonly(
          "measured_state",
          [](py::object self) {
            return LiveStateView(self.cast<PySimulation&>().sim().measured_state(), self);
          },
          "What a controller sees now (with measurement noise): a read-only live view like state.")
      .def_property_readonly(
          "actuators", [](const PySimulation& s) { return VectorToArray(s.sim().actuators()); },
          "The actuator values now (after limits and rates).")
      .def_property_readonly("obstacles",
                             [](PySimulation& s) {
                               PySimulation::InUse in_use(s, "obstacles");
                               return s.sim().obstacles();
                             })
      .def_property_readonly(
          "clearance", [](const PySimulation& s) { return s.sim().clearance(); },
          "Hull-to-nearest-obstacle (or seabed) clearance at the last output "
          "row, m (inf without obstacles).")
      .def_property_readonly("collided", [](const PySimulation& s) { return s.sim().collided(); })
      .def_property_readonly("goal_reached",
                             [](const PySimulation& s) { return s.sim().goal_reached(); })
      .def_property_readonly(
          "last_plan",
          [](PySimulation& s) -> py::object {
            PySimulation::InUse in_use(s, "last_plan");
            const ControlResult& r = s.sim().last_result();
            if (r.command.size() == 0) return py::none();
            return py::cast(r);
          },
          "The last control period's Plan (None before the first).")
      .def_property_readonly(
          "trajectory",
          [](PySimulation& s) {
            PySimulation::InUse in_use(s, "trajectory");
            const TrajectoryTable& t = s.sim().trajectory();
            const auto cols = static_cast<py::ssize_t>(t.columns().size());
            const auto rows = static_cast<py::ssize_t>(t.rows());
            py::array_t<double> a({rows, cols});
            if (rows > 0) std::copy_n(t.Row(0), rows * cols, a.mutable_data());
            return a;
          },
          "trajectory.csv so far as an array (rows, columns); a copy.")
      .def_property_readonly("trajectory_columns",
                             [](const PySimulation& s) { return s.sim().trajectory().columns(); })
      .def_property_readonly(
          "metrics",
          [](PySimulation& s) {
            PySimulation::InUse in_use(s, "metrics");
            if (s.sim().done()) s.sim().Finish();
            return MetricsDict(s.sim().metrics());
          },
          "metrics.json's dict: final once the run is over, the figures so far "
          "before.")
      .def_property_readonly("log",
                             [](PySimulation& s) {
                               PySimulation::InUse in_use(s, "log");
                               return s.sim().log();
                             })
      .def(
          "render",
          [](PySimulation& s, std::optional<int> width, std::optional<int> height,
             std::optional<std::string> camera, std::optional<std::string> backend) {
            PySimulation::InUse in_use(s, "render()");
            return RenderFrame(s, width, height, camera, backend);
          },
          py::arg("width") = py::none(), py::arg("height") = py::none(),
          py::arg("camera") = py::none(), py::arg("backend") = py::none(),
          "The current frame as an (H, W, 3) uint8 array, drawn off-screen (no display); size, "
          "camera and GL backend (auto: EGL, else OSMesa; egl; osmesa) default to the world's "
          "render block.")
      .def_property_readonly(
          "render_backend",
          [](PySimulation& s) -> py::object {
            PySimulation::InUse in_use(s, "render_backend");
            if (!s.renderer()) return py::none();
            return py::cast(s.renderer()->context().backend());
          },
          "The GL backend of the last render() (egl or osmesa), None before the first.");
}

}  // namespace auvsim::python
