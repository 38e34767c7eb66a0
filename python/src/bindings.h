#pragma once
// What the binding files of the _auvsim extension share: the handles Python holds, the
// conversions between numpy and the engine's types, and one Bind function per file.

#include <memory>
#include <mutex>
#include <string>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "engine/sim/controller.h"
#include "engine/sim/simulation.h"
#include "engine/world/world.h"

namespace auvsim::python {

namespace py = pybind11;

// A compiled world as Python holds it: shared by every simulation and controller made from it,
// so it outlives them whatever order Python drops them in.
struct WorldHandle {
  std::shared_ptr<const World> world;
  std::string resolved_yaml;  // WriteWorldYaml(spec), computed once
};
using WorldPtr = std::shared_ptr<WorldHandle>;

// Ipopt 3.11's MUMPS keeps global state, so two MPC solves must never run at once: every
// built-in closed-loop controller handed out by this module computes under this mutex.
std::mutex& SolverMutex();
// Wraps a controller so its Compute runs under SolverMutex() (open loop is left as it is).
std::unique_ptr<Controller> SerializeSolves(std::unique_ptr<Controller> controller,
                                            const std::string& kind);
// The world's own controller (controller.kind), serialized as above.
std::unique_ptr<Controller> MakeBuiltInController(const World& world);

// The 12 state numbers in trajectory.csv's order: x y z phi theta psi u v w p q r.
py::array_t<double> StateToArray(const VehicleState& state);
VehicleState StateFromArray(const py::handle& values, const char* what);
// A float64 vector of exactly `size` finite-or-not values; raises ValueError naming `what` and
// the shape it got otherwise.
Eigen::VectorXd VectorFromArray(const py::handle& values, long size, const char* what);
py::array_t<double> VectorToArray(const Eigen::VectorXd& v);

// Thrown as auvsim.SimulationDone (a RuntimeError): a step after the run is over.
struct SimulationDoneError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

void BindWorld(py::module_& m);
void BindSimulation(py::module_& m);
void BindControllers(py::module_& m);
void BindBatch(py::module_& m);
void BindRender(py::module_& m);
void BindRun(py::module_& m);

}  // namespace auvsim::python
