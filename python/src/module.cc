// The _auvsim extension: the C++ half of the Python package auvsim (python/auvsim/).

#include "python/src/bindings.h"

PYBIND11_MODULE(_auvsim, m) {
  namespace py = auvsim::python;
  m.doc() = "auvsim's C++ core; import the auvsim package instead.";
  m.attr("__version__") = AUVSIM_VERSION;
  py::BindWorld(m);
  py::BindSimulation(m);
  py::BindControllers(m);
  py::BindBatch(m);
  py::BindRender(m);
  py::BindRun(m);
}
