// auvsim._BatchStepper: steps many simulations one control period each in C++ threads with the
// GIL released, and gathers their states as batched arrays (what VectorEnv is built on).

#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <set>
#include <thread>

#include <pybind11/stl.h>

#include "python/src/avoidance_terms.h"
#include "python/src/py_simulation.h"

namespace auvsim::python {
namespace {

// A fixed pool: Run(job) calls job(k) for k = 0 .. threads-1, k = 0 on the calling thread, and
// returns when all are done. Threads are kept between calls: starting them per step would cost
// about as much as stepping a small batch. Both waits spin for up to kSpin before they sleep:
// a batch step takes about a millisecond and VectorEnv calls the next one a fraction of a
// millisecond later, while waking a sleeping thread costs tens of microseconds each way.
class ThreadPool {
 public:
  explicit ThreadPool(int threads) {
    for (int k = 1; k < threads; ++k) workers_.emplace_back([this, k] { Work(k); });
  }
  ~ThreadPool() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_.store(true);
    }
    start_.notify_all();
    for (std::thread& t : workers_) t.join();
  }
  int threads() const { return static_cast<int>(workers_.size()) + 1; }

  void Run(const std::function<void(int)>& job) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      job_ = &job;
      pending_.store(static_cast<int>(workers_.size()));
      generation_.fetch_add(1);
    }
    start_.notify_all();
    job(0);
    auto all_done = [this] { return pending_.load() == 0; };
    if (!SpinUntil(all_done)) {
      std::unique_lock<std::mutex> lock(mutex_);
      finished_.wait(lock, all_done);
    }
  }

 private:
  static constexpr std::chrono::microseconds kSpin{200};

  template <class Predicate>
  static bool SpinUntil(const Predicate& ready) {
    const auto until = std::chrono::steady_clock::now() + kSpin;
    do {
      for (int k = 0; k < 64; ++k) {
        if (ready()) return true;
      }
      std::this_thread::yield();  // a busy machine's other threads get the core meanwhile
    } while (std::chrono::steady_clock::now() < until);
    return ready();
  }

  void Work(int index) {
    long seen = 0;
    auto started = [&] { return stop_.load() || generation_.load() != seen; };
    for (;;) {
      if (!SpinUntil(started)) {
        std::unique_lock<std::mutex> lock(mutex_);
        start_.wait(lock, started);
      }
      if (stop_.load()) return;
      seen = generation_.load();
      (*job_)(index);  // job_ is written before generation_ is advanced (sequentially consistent)
      if (pending_.fetch_sub(1) == 1) {
        // Under the lock: Run checks pending_ and starts waiting while holding it, so the
        // notification cannot fall between the two.
        std::lock_guard<std::mutex> lock(mutex_);
        finished_.notify_one();
      }
    }
  }

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_, finished_;
  const std::function<void(int)>* job_ = nullptr;
  std::atomic<long> generation_{0};
  std::atomic<int> pending_{0};
  std::atomic<bool> stop_{false};
};

py::dict Observe(const std::vector<PySimulation*>& sims) {
  const auto n = static_cast<py::ssize_t>(sims.size());
  const py::ssize_t inputs = n ? sims[0]->sim().num_inputs() : 0;
  py::ssize_t max_obstacles = 0;
  for (PySimulation* s : sims) {
    max_obstacles = std::max<py::ssize_t>(max_obstacles, s->sim().obstacles().size());
  }
  py::array_t<double> state({n, py::ssize_t{12}}), measured({n, py::ssize_t{12}});
  py::array_t<double> time(n), clearance(n), actuators({n, inputs});
  py::array_t<double> obstacles({n, max_obstacles, py::ssize_t{3}});
  py::array_t<bool> done(n), collided(n), goal(n);
  for (py::ssize_t i = 0; i < n; ++i) {
    const Simulation& s = sims[i]->sim();
    std::copy_n(s.state().position.data(), 12, state.mutable_data(i, 0));
    std::copy_n(s.measured_state().position.data(), 12, measured.mutable_data(i, 0));
    time.mutable_at(i) = s.time();
    clearance.mutable_at(i) = s.clearance();
    const Eigen::VectorXd u = s.actuators();
    std::copy_n(u.data(), inputs, actuators.mutable_data(i, 0));
    double* const row = obstacles.mutable_data() + i * 3 * max_obstacles;  // may be 0 wide
    double* o = row;
    for (const ObstacleState& ob : s.obstacles()) o = std::copy_n(ob.position.data(), 3, o);
    std::fill(o, row + 3 * max_obstacles, std::numeric_limits<double>::quiet_NaN());
    done.mutable_at(i) = s.done();
    collided.mutable_at(i) = s.collided();
    goal.mutable_at(i) = s.goal_reached();
  }
  py::dict out;
  out["state"] = state;
  out["measured_state"] = measured;
  out["time"] = time;
  out["clearance"] = clearance;
  out["actuators"] = actuators;
  out["obstacles"] = obstacles;
  out["done"] = done;
  out["collided"] = collided;
  out["goal_reached"] = goal;
  return out;
}

class BatchStepper {
 public:
  explicit BatchStepper(int threads)
      : pool_(threads > 0 ? threads : std::max(1u, std::thread::hardware_concurrency())) {}

  py::dict Step(const std::vector<PySimulation*>& sims, py::handle commands_in,
                const std::optional<py::dict>& avoidance, py::handle previous_distance) {
    const auto n = static_cast<py::ssize_t>(sims.size());
    if (std::set<PySimulation*>(sims.begin(), sims.end()).size() != sims.size()) {
      throw py::value_error("step: the same Simulation appears twice in the batch");
    }
    const int inputs = n ? sims[0]->sim().num_inputs() : 0;
    std::vector<std::unique_ptr<PySimulation::InUse>> in_use;
    for (py::ssize_t i = 0; i < n; ++i) {
      in_use.push_back(
          std::make_unique<PySimulation::InUse>(*sims[i], "step: simulation " + std::to_string(i)));
      if (sims[i]->sim().num_inputs() != inputs) {
        throw py::value_error("step: simulations " + std::to_string(i) +
                              " and 0 have different numbers of inputs");
      }
      sims[i]->CheckNotDone(("step: simulation " + std::to_string(i)).c_str());
    }
    auto commands =
        py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(commands_in);
    if (!commands || commands.ndim() != 2 || commands.shape(0) != n ||
        commands.shape(1) != inputs) {
      throw py::value_error("step: expected commands of shape (" + std::to_string(n) + ", " +
                            std::to_string(inputs) + ")");
    }
    const double* c = commands.data();
    for (py::ssize_t k = 0; k < n * inputs; ++k) {
      if (!std::isfinite(c[k])) {
        throw py::value_error("step: commands[" + std::to_string(k / inputs) + ", " +
                              std::to_string(k % inputs) + "] is not finite");
      }
    }
    std::optional<AvoidanceBatch> terms;
    if (avoidance) terms.emplace(*avoidance, previous_distance, n);
    ForEach(n, "step", [&](py::ssize_t i) {
      sims[i]->sim().Step(Eigen::Map<const Eigen::VectorXd>(c + i * inputs, inputs));
      if (terms) terms->Evaluate(i, sims[i]->sim());
    });
    py::dict out = Observe(sims);
    if (terms) terms->Into(&out);
    return out;
  }
  // Resets sims[i] with seeds[i] (Simulation::Reset builds a new plant: milliseconds, so
  // VectorEnv's auto-resets are worth spreading over the threads too).
  void Reset(const std::vector<PySimulation*>& sims, const std::vector<unsigned>& seeds) {
    const auto n = static_cast<py::ssize_t>(sims.size());
    if (seeds.size() != sims.size()) {
      throw py::value_error("reset: " + std::to_string(sims.size()) + " simulations but " +
                            std::to_string(seeds.size()) + " seeds");
    }
    if (std::set<PySimulation*>(sims.begin(), sims.end()).size() != sims.size()) {
      throw py::value_error("reset: the same Simulation appears twice in the batch");
    }
    std::vector<std::unique_ptr<PySimulation::InUse>> in_use;
    for (py::ssize_t i = 0; i < n; ++i) {
      in_use.push_back(std::make_unique<PySimulation::InUse>(
          *sims[i], "reset: simulation " + std::to_string(i)));
    }
    ForEach(n, "reset", [&](py::ssize_t i) { sims[i]->sim().Reset(seeds[i]); });
  }
  int threads() const { return pool_.threads(); }

 private:
  // job(i) for i = 0 .. n-1 in the pool's threads with the GIL released; the first failure is
  // rethrown as "<what>: simulation i: ..." once all are done. Each thread owns a contiguous
  // share of the batch, the same simulations every call, so their state stays in that core's
  // caches (taking the next free index sent each simulation to either core, and scaled worse
  // the larger the batch); a thread done with its share takes from the back of the others'
  // shares, since steps differ in cost (clearance queries near obstacles, a fresh episode) and
  // fixed halves alone left one thread waiting.
  void ForEach(py::ssize_t n, const char* what, const std::function<void(py::ssize_t)>& job) {
    std::vector<std::string> errors(n);
    const int threads = pool_.threads();
    std::vector<std::atomic<std::uint64_t>> shares(threads);  // [begin << 32 | end) each
    for (int k = 0; k < threads; ++k) {
      const std::uint64_t begin = n * k / threads, end = n * (k + 1) / threads;
      shares[k].store(begin << 32 | end);
    }
    auto run = [&](py::ssize_t i) {
      try {
        job(i);
      } catch (const std::exception& e) {
        errors[i] = e.what();
      }
    };
    {
      py::gil_scoped_release release;
      pool_.Run([&](int k) {
        for (py::ssize_t i; (i = Take(shares[k], /*front=*/true)) >= 0;) run(i);
        for (int d = 1; d < threads; ++d) {
          for (py::ssize_t i; (i = Take(shares[(k + d) % threads], /*front=*/false)) >= 0;) run(i);
        }
      });
    }
    for (py::ssize_t i = 0; i < n; ++i) {
      if (!errors[i].empty()) {
        throw std::runtime_error(std::string(what) + ": simulation " + std::to_string(i) + ": " +
                                 errors[i]);
      }
    }
  }

  // The first (front) or last index of a share, removed from it; -1 when it is empty.
  static py::ssize_t Take(std::atomic<std::uint64_t>& share, bool front) {
    std::uint64_t range = share.load();
    for (;;) {
      const std::uint64_t begin = range >> 32, end = range & 0xffffffffu;
      if (begin >= end) return -1;
      const std::uint64_t taken = front ? (begin + 1) << 32 | end : begin << 32 | (end - 1);
      if (share.compare_exchange_weak(range, taken)) {
        return static_cast<py::ssize_t>(front ? begin : end - 1);
      }
    }
  }

  ThreadPool pool_;
};

}  // namespace

void BindBatch(py::module_& m) {
  py::class_<BatchStepper>(m, "_BatchStepper")
      .def(py::init<int>(), py::arg("threads") = 0)
      .def_property_readonly("threads", &BatchStepper::threads)
      .def("step", &BatchStepper::Step, py::arg("sims"), py::arg("commands"),
           py::arg("avoidance") = py::none(), py::arg("previous_distance") = py::none(),
           "Steps sims[i] with commands[i] (shape (n, inputs)) in the pool's threads, GIL "
           "released; returns the batched observation dict. With `avoidance` (AvoidanceEnv's "
           "stacked episode constants) and `previous_distance`, the threads also compute "
           "AvoidanceEnv's observation, reward and end flags (avoidance_terms.h).")
      .def("reset", &BatchStepper::Reset, py::arg("sims"), py::arg("seeds"),
           "Resets sims[i] with seeds[i] in the pool's threads, GIL released.");
  m.def(
      "_observe",
      [](const std::vector<PySimulation*>& sims, const std::optional<py::dict>& avoidance,
         py::handle previous_distance) {
        std::vector<std::unique_ptr<PySimulation::InUse>> in_use;
        for (PySimulation* s : sims)
          in_use.push_back(std::make_unique<PySimulation::InUse>(*s, "observe"));
        py::dict out = Observe(sims);
        if (avoidance) {
          AvoidanceBatch terms(*avoidance, previous_distance,
                               static_cast<py::ssize_t>(sims.size()));
          for (size_t i = 0; i < sims.size(); ++i) terms.Evaluate(i, sims[i]->sim());
          terms.Into(&out);
        }
        return out;
      },
      py::arg("sims"), py::arg("avoidance") = py::none(),
      py::arg("previous_distance") = py::none());
  m.attr("AVOIDANCE_NEAREST") = AvoidanceTerms::kNearest;
  m.attr("AVOIDANCE_FAR") = AvoidanceTerms::kFar;
  m.attr("AVOIDANCE_SAFE") = AvoidanceTerms::kSafe;
  // For python/bench: the wall seconds of `count` Step(command) calls made from C++, the
  // baseline that Simulation.step's per-call overhead is measured against.
  m.def(
      "_time_cpp_steps",
      [](PySimulation& s, py::handle command, long count) {
        const Eigen::VectorXd u = VectorFromArray(command, s.sim().num_inputs(), "command");
        PySimulation::InUse in_use(s, "_time_cpp_steps");
        py::gil_scoped_release release;
        const auto start = std::chrono::steady_clock::now();
        for (long k = 0; k < count && !s.sim().done(); ++k) s.sim().Step(u);
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      },
      py::arg("sim"), py::arg("command"), py::arg("count"));
}

}  // namespace auvsim::python
