// auvsim._run_world: `auvsim run WORLD --out DIR` from Python (the world's own controller).

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <thread>

#include <pybind11/stl/filesystem.h>

#include "app/output_dir.h"
#include "app/run_world.h"
#include "engine/record/atomic_file.h"
#include "engine/record/run_schema.h"
#include "python/src/bindings.h"
#include "python/src/render.h"

namespace auvsim::python {

void BindRun(py::module_& m) {
  m.def(
      "_run_world",
      [](WorldPtr handle, const std::filesystem::path& out, bool render) {
        const World& world = *handle->world;
        // As RunCommand: the folder is proven writable and the resolved world written first.
        PrepareOutputDirectory(out);
        WriteFileAtomically(out / run_schema::kResolvedWorldFile, handle->resolved_yaml);
        RunOptions options;
        options.out_dir = out;
        options.progress = ProgressMode::kQuiet;
        // RunWorld runs on a thread of its own so that this one can take the GIL now and then
        // to let Ctrl-C through: it then stops the run as `auvsim run` does on SIGINT (files
        // written, completed: false) and raises KeyboardInterrupt.
        std::atomic<bool> stop{false};
        options.stop_requested = &stop;
        RunResult result;
        std::exception_ptr failure;
        bool finished = false, interrupted = false;
        std::mutex mutex;
        std::condition_variable finished_cv;
        {
          py::gil_scoped_release release;
          std::thread runner([&] {
            try {
              // RunWorld builds its own controller, unserialized: hold the solver lock.
              std::unique_lock<std::mutex> solver(SolverMutex(), std::defer_lock);
              if (world.spec.controller.kind != "open_loop") solver.lock();
              result = RunWorld(world, options);
            } catch (...) {
              failure = std::current_exception();
            }
            std::lock_guard<std::mutex> lock(mutex);
            finished = true;
            finished_cv.notify_one();
          });
          std::unique_lock<std::mutex> lock(mutex);
          while (!finished_cv.wait_for(lock, std::chrono::milliseconds(50),
                                       [&] { return finished; })) {
            if (interrupted) continue;
            lock.unlock();
            {
              py::gil_scoped_acquire acquire;
              interrupted = PyErr_CheckSignals() != 0;  // KeyboardInterrupt stays pending
            }
            if (interrupted) stop = true;
            lock.lock();
          }
          lock.unlock();
          runner.join();
        }
        if (interrupted) throw py::error_already_set();
        if (failure) std::rethrow_exception(failure);
        py::dict metrics = py::module_::import("json").attr("loads")(MetricsToJson(result.metrics));
        py::object report = py::none();
        if (render && result.exit_code != kExitInterrupted) report = RenderRun(out, world);
        return py::make_tuple(metrics, result.exit_code, report);
      },
      py::arg("world"), py::arg("out"), py::arg("render"));
}

}  // namespace auvsim::python
