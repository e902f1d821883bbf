#pragma once

// Python's headers first: they name a struct member `slots`, which Qt defines as a macro.
#include <pybind11/pybind11.h>

// The simulation side of `import keyswarm` (private to the Python module).

#include "py_document.h"

namespace ks::python {

namespace py = pybind11;

struct SimulationState;
/// A simulation of the document as it is now (doc.simulate()).
py::object simulationOf(const DocumentPtr& doc, int threads);

void bindSimulation(py::module_& m);

} // namespace ks::python
