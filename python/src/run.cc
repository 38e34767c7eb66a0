// auvsim._run_world: `auvsim run WORLD --out DIR` from Python (the world's own controller).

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
        RunResult result;
        {
          py::gil_scoped_release release;
          // RunWorld builds its own controller, unserialized: hold the solver lock for the run.
          std::unique_lock<std::mutex> lock(SolverMutex(), std::defer_lock);
          if (world.spec.controller.kind != "open_loop") lock.lock();
          result = RunWorld(world, options);
        }
        py::dict metrics = py::module_::import("json").attr("loads")(MetricsToJson(result.metrics));
        py::object report = py::none();
        if (render && result.exit_code != kExitInterrupted) report = RenderRun(out, world);
        return py::make_tuple(metrics, result.exit_code, report);
      },
      py::arg("world"), py::arg("out"), py::arg("render"));
}

}  // namespace auvsim::python
