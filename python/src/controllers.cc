// The built-in controllers as objects: auvsim.MpcController(world), GpMpcController(world),
// OpenLoopController(world), each with compute(measured_state, t, obstacles, applied).

#include <pybind11/stl.h>

#include "app/controller_factory.h"
#include "engine/world/obstacle_motion.h"
#include "python/src/bindings.h"

namespace auvsim::python {
namespace {

class PyController {
 public:
  // Builds `kind` on a copy of the world that asks for it, so any world can be driven by any
  // built-in controller with that world's settings for it (controller.mpc, controller.gp, ...).
  PyController(WorldPtr world, std::string kind)
      : world_(std::move(world)), kind_(std::move(kind)) {
    auto copy = std::make_shared<World>(*world_->world);
    copy->spec.controller.kind = kind_;
    controller_world_ = copy;
    py::gil_scoped_release release;  // a GP-MPC may train its residual model here
    controller_ = SerializeSolves(MakeController(*controller_world_), kind_);
  }

  py::tuple Compute(py::handle measured, double t,
                    std::optional<std::vector<ObstacleState>> obstacles, py::object applied) {
    const World& world = *controller_world_;
    ControlRequest request;
    request.t = t;
    request.measured = StateFromArray(measured, "compute(measured_state)");
    request.applied = applied.is_none()
                          ? Eigen::VectorXd::Zero(world.NumInputs()).eval()
                          : VectorFromArray(applied, world.NumInputs(), "compute(applied)");
    const ObstacleStates states = obstacles ? *obstacles : ObstacleMotion(world.spec).states();
    request.obstacles = &states;
    ControlResult result;
    {
      py::gil_scoped_release release;
      result = controller_->Compute(request);
    }
    for (const std::string& line : controller_->DrainLog()) log_.append(line).push_back('\n');
    py::array_t<double> command = VectorToArray(result.command);  // before result is moved
    return py::make_tuple(command, py::cast(std::move(result)));
  }

  py::dict Metrics() const {
    std::map<std::string, std::map<std::string, double>> figures;
    controller_->ReportMetrics(&figures);
    return py::cast(figures);
  }
  std::string DrainedLog() { return std::exchange(log_, {}); }
  const std::string& kind() const { return kind_; }
  const WorldPtr& world() const { return world_; }

 private:
  WorldPtr world_;
  std::string kind_;
  std::shared_ptr<const World> controller_world_;
  std::unique_ptr<Controller> controller_;
  std::string log_;
};

}  // namespace

void BindControllers(py::module_& m) {
  py::class_<PyController>(m, "Controller",
                           "A built-in controller; use MpcController, GpMpcController or "
                           "OpenLoopController to make one.")
      .def(py::init<WorldPtr, std::string>(), py::arg("world"), py::arg("kind"),
           "Builds controller.kind `kind` ('open_loop', 'mpc', 'gp_mpc') with the world's "
           "settings for it. Raises RuntimeError when it cannot be built.")
      .def("compute", &PyController::Compute, py::arg("measured_state"), py::arg("t"),
           py::arg("obstacles") = py::none(), py::arg("applied") = py::none(),
           "(command, plan) for the measured state (x y z phi theta psi u v w p q r) at time t. "
           "obstacles: Simulation.obstacles (default: the world's obstacles where written); "
           "applied: the actuator values now (default zeros). Keeps its warm start between calls.")
      .def_property_readonly("kind", &PyController::kind)
      .def_property_readonly("world", &PyController::world)
      .def("metrics", &PyController::Metrics,
           "The figures it adds to metrics.json (e.g. {'mpc': {'solves': ..., ...}}).")
      .def("log", &PyController::DrainedLog, "Log lines since the last call (solver failures).")
      .def("__repr__",
           [](const PyController& c) { return "<auvsim." + c.kind() + " controller>"; });
}

}  // namespace auvsim::python
