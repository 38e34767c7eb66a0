#include <cstddef>
#include <sstream>

#include "app/controller_factory.h"
#include "python/src/bindings.h"

namespace auvsim::python {

// VehicleState is position, euler, nu back to back: trajectory.csv's order in memory.
static_assert(sizeof(VehicleState) == 12 * sizeof(double));
static_assert(offsetof(VehicleState, euler) == 3 * sizeof(double));
static_assert(offsetof(VehicleState, nu) == 6 * sizeof(double));

namespace {

std::string ShapeOf(const py::array& a) {
  std::ostringstream out;
  out << "(";
  for (py::ssize_t k = 0; k < a.ndim(); ++k) out << (k ? ", " : "") << a.shape(k);
  out << (a.ndim() == 1 ? ",)" : ")");
  return out.str();
}

class SerializedController : public Controller {
 public:
  explicit SerializedController(std::unique_ptr<Controller> inner) : inner_(std::move(inner)) {}
  ControlResult Compute(const ControlRequest& request) override {
    std::lock_guard<std::mutex> lock(SolverMutex());
    return inner_->Compute(request);
  }
  void ReportMetrics(std::map<std::string, std::map<std::string, double>>* metrics) const override {
    inner_->ReportMetrics(metrics);
  }
  std::vector<std::string> DrainLog() override { return inner_->DrainLog(); }

 private:
  std::unique_ptr<Controller> inner_;
};

}  // namespace

std::mutex& SolverMutex() {
  static std::mutex mutex;
  return mutex;
}

std::unique_ptr<Controller> SerializeSolves(std::unique_ptr<Controller> controller,
                                            const std::string& kind) {
  if (kind == "open_loop") return controller;
  return std::make_unique<SerializedController>(std::move(controller));
}

std::unique_ptr<Controller> MakeBuiltInController(const World& world) {
  return SerializeSolves(MakeController(world), world.spec.controller.kind);
}

Eigen::VectorXd VectorFromArray(const py::handle& values, long size, const char* what) {
  py::array_t<double, py::array::forcecast> a;
  try {
    a = py::array_t<double, py::array::forcecast>::ensure(values);
  } catch (const py::error_already_set&) {
  }
  if (!a) {
    throw py::type_error(std::string(what) + ": expected an array of " + std::to_string(size) +
                         " numbers, got " + std::string(py::str(py::type::of(values))));
  }
  if (a.ndim() != 1 || a.shape(0) != size) {
    throw py::value_error(std::string(what) + ": expected shape (" + std::to_string(size) +
                          ",), got shape " + ShapeOf(a));
  }
  Eigen::VectorXd v(size);
  auto r = a.unchecked<1>();
  for (long k = 0; k < size; ++k) v[k] = r(k);
  return v;
}

py::array_t<double> VectorToArray(const Eigen::VectorXd& v) {
  py::array_t<double> a(v.size());
  std::copy(v.data(), v.data() + v.size(), a.mutable_data());
  return a;
}

py::array_t<double> StateToArray(const VehicleState& state) {
  py::array_t<double> a(12);
  std::copy_n(state.position.data(), 12, a.mutable_data());  // contiguous, see static_assert
  return a;
}

VehicleState StateFromArray(const py::handle& values, const char* what) {
  const Eigen::VectorXd v = VectorFromArray(values, 12, what);
  if (!v.allFinite()) throw py::value_error(std::string(what) + ": has a non-finite value");
  VehicleState s;
  s.position = v.segment<3>(0);
  s.euler = v.segment<3>(3);
  s.nu = v.segment<6>(6);
  return s;
}

}  // namespace auvsim::python
