// auvsim.World, load_world, load_world_string and auvsim.WorldError.

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "engine/record/run_schema.h"
#include "engine/spec/load_world.h"
#include "python/src/bindings.h"

namespace auvsim::python {
namespace {

WorldPtr Compile(const LoadedWorld& loaded) {
  auto handle = std::make_shared<WorldHandle>();
  handle->world = std::make_shared<const World>(CompileWorld(loaded));
  handle->resolved_yaml = WriteWorldYaml(handle->world->spec);
  return handle;
}

py::array_t<double> Vec3ToArray(const Vec3& v) { return VectorToArray(Eigen::VectorXd(v)); }

py::list ObstacleSpecs(const WorldSpec& spec) {
  py::list out;
  for (size_t i = 0; i < spec.obstacles.size(); ++i) {
    py::dict d;
    d["id"] = static_cast<int>(i);
    std::visit(
        [&](const auto& o) {
          using T = std::decay_t<decltype(o)>;
          d["kind"] = T::kKey;
          d["position"] = Vec3ToArray(o.position);
          d["velocity"] = Vec3ToArray(o.motion.velocity);
          d["moving"] = !o.motion.velocity.isZero();
          if constexpr (std::is_same_v<T, EllipsoidSpec>) {
            d["radii"] = Vec3ToArray(o.radii);
          } else if constexpr (std::is_same_v<T, CylinderSpec>) {
            d["radii"] = Vec3ToArray(Vec3(o.radii.x(), o.radii.y(), 0.5 * o.height));
          } else {
            d["file"] = o.file;
            d["scale"] = Vec3ToArray(o.scale);
          }
        },
        spec.obstacles[i]);
    out.append(d);
  }
  return out;
}

std::vector<std::string> InputNames(const World& world) {
  std::vector<std::string> names;
  for (std::string_view n : run_schema::InputColumns(world.NumInputs() == 6)) names.emplace_back(n);
  return names;
}

std::pair<Eigen::VectorXd, Eigen::VectorXd> InputLimits(const World& world) {
  const ActuationSpec& a = world.spec.vehicle.actuation;
  if (world.NumInputs() == 6) return {a.tau_min, a.tau_max};
  Eigen::VectorXd low(3), high(3);
  low << a.thrust.min, a.rudder.min, a.stern.min;
  high << a.thrust.max, a.rudder.max, a.stern.max;
  return {low, high};
}

}  // namespace

void BindWorld(py::module_& m) {
  static py::exception<SpecError> world_error(m, "WorldError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const SpecError& e) {
      py::object error = py::handle(world_error.ptr())(e.what());
      error.attr("file") = e.where().file;
      error.attr("line") = e.where().line;
      error.attr("column") = e.where().column;
      error.attr("key") = e.key_path();
      PyErr_SetObject(world_error.ptr(), error.ptr());
    }
  });

  py::class_<WorldHandle, WorldPtr>(m, "World",
                                    "A compiled, immutable world (load_world / load_world_string).")
      .def_property_readonly("name", [](const WorldHandle& w) { return w.world->spec.name; })
      .def_property_readonly("file", [](const WorldHandle& w) { return w.world->file; })
      .def_property_readonly(
          "yaml", [](const WorldHandle& w) { return w.resolved_yaml; },
          "The resolved world (every override and default) as YAML.")
      .def_property_readonly("controller_kind",
                             [](const WorldHandle& w) { return w.world->spec.controller.kind; })
      .def_property_readonly("control_period",
                             [](const WorldHandle& w) { return w.world->spec.controller.period; })
      .def_property_readonly("physics_rate",
                             [](const WorldHandle& w) { return w.world->spec.physics.rate; })
      .def_property_readonly("duration",
                             [](const WorldHandle& w) { return w.world->spec.mission.duration; })
      .def_property_readonly("seed", [](const WorldHandle& w) { return w.world->spec.noise.seed; })
      .def_property_readonly("num_inputs",
                             [](const WorldHandle& w) { return w.world->NumInputs(); })
      .def_property_readonly("input_names",
                             [](const WorldHandle& w) { return InputNames(*w.world); })
      .def_property_readonly(
          "input_low",
          [](const WorldHandle& w) { return VectorToArray(InputLimits(*w.world).first); })
      .def_property_readonly(
          "input_high",
          [](const WorldHandle& w) { return VectorToArray(InputLimits(*w.world).second); })
      .def_property_readonly("state_names",
                             [](const WorldHandle&) {
                               return std::vector<std::string>(run_schema::kStateColumns.begin(),
                                                               run_schema::kStateColumns.end());
                             })
      .def_property_readonly("initial_state",
                             [](const WorldHandle& w) {
                               const InitialStateSpec& i = w.world->spec.vehicle.initial;
                               VehicleState s;
                               s.position = Vec3(i.x, i.y, i.z);
                               s.euler = Vec3(i.phi, i.theta, i.psi);
                               s.nu << i.u, i.v, i.w, i.p, i.q, i.r;
                               return StateToArray(s);
                             })
      .def_property_readonly("goal",
                             [](const WorldHandle& w) -> py::object {
                               const auto& goal = w.world->spec.mission.goal;
                               if (!goal) return py::none();
                               return Vec3ToArray(goal->position);
                             })
      .def_property_readonly("goal_tolerance",
                             [](const WorldHandle& w) -> py::object {
                               const auto& goal = w.world->spec.mission.goal;
                               if (!goal) return py::none();
                               return py::float_(goal->tolerance);
                             })
      .def_property_readonly(
          "seabed_depth",
          [](const WorldHandle& w) { return w.world->spec.environment.seabed_depth; })
      .def_property_readonly(
          "obstacles", [](const WorldHandle& w) { return ObstacleSpecs(w.world->spec); },
          "The obstacles as written: id, kind, position, velocity, moving and "
          "radii (cylinders: [l, h, height/2]) or file/scale (meshes).")
      .def_property_readonly("has_reference",
                             [](const WorldHandle& w) { return w.world->reference.active(); })
      .def(
          "reference_position",
          [](const WorldHandle& w, py::array_t<double, py::array::forcecast> t) {
            if (!w.world->reference.active()) {
              throw py::value_error("reference_position: this world's mission has no reference");
            }
            auto times = py::array_t<double, py::array::forcecast>::ensure(t.attr("reshape")(-1));
            auto r = times.unchecked<1>();
            std::vector<py::ssize_t> shape(t.shape(), t.shape() + t.ndim());
            shape.push_back(3);
            py::array_t<double> out(shape);
            double* o = out.mutable_data();
            for (py::ssize_t k = 0; k < r.shape(0); ++k) {
              const Vec3 p = w.world->reference.Position(r(k));
              o[3 * k] = p.x(), o[3 * k + 1] = p.y(), o[3 * k + 2] = p.z();
            }
            return out;
          },
          py::arg("t"), "The reference CB position at time(s) t: shape t.shape + (3,).")
      .def("__repr__", [](const WorldHandle& w) {
        return "<auvsim.World '" + w.world->spec.name +
               "' controller=" + w.world->spec.controller.kind +
               " obstacles=" + std::to_string(w.world->spec.obstacles.size()) + ">";
      });

  m.def(
      "_load_world",
      [](const std::filesystem::path& path, const std::vector<std::string>& overrides) {
        return Compile(LoadWorldFile(path, overrides));
      },
      py::arg("path"), py::arg("overrides"));
  m.def(
      "_load_world_string",
      [](const std::string& text, const std::string& name,
         const std::vector<std::string>& overrides, const std::filesystem::path& base_dir) {
        return Compile(LoadWorldString(text, name, overrides, base_dir));
      },
      py::arg("text"), py::arg("name"), py::arg("overrides"), py::arg("base_dir"));
}

}  // namespace auvsim::python
