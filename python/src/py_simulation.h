#pragma once
// auvsim.Simulation: one engine Simulation with the world it needs kept alive, the world's
// built-in controller made only when first asked for (an MPC or a GP fit costs time), and the
// renderer of sim.render() made on the first frame.

#include <atomic>
#include <memory>
#include <optional>

#include "python/src/bindings.h"

namespace auvsim::python {

class LiveRenderer;  // render.cc

class PySimulation {
 public:
  PySimulation(WorldPtr world, std::optional<double> duration, bool stop_at_goal);
  ~PySimulation();

  Simulation& sim() { return *sim_; }
  const Simulation& sim() const { return *sim_; }
  const WorldPtr& world() const { return world_; }

  // Builds the world's controller if it is not there yet. Throws std::runtime_error when it
  // cannot be built.
  void EnsureBuiltInController();
  // Raises SimulationDoneError naming why the run ended.
  void CheckNotDone(const char* what) const;

  std::unique_ptr<LiveRenderer>& renderer() { return renderer_; }

  // Claims the simulation for one call (taken with the GIL held, kept while the call runs
  // without it): a second thread's call on the same simulation raises RuntimeError naming
  // `what` instead of racing the first.
  class InUse {
   public:
    InUse(PySimulation& s, const std::string& what);
    ~InUse() { s_.busy_ = false; }
    InUse(const InUse&) = delete;
    InUse& operator=(const InUse&) = delete;

   private:
    PySimulation& s_;
  };

 private:
  std::atomic<bool> busy_{false};
  WorldPtr world_;
  std::unique_ptr<Simulation> sim_;
  bool has_builtin_ = false;
  std::unique_ptr<LiveRenderer> renderer_;
};

}  // namespace auvsim::python
