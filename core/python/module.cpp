// `import keyswarm`: the document and the engine for Python scripts (docs/python.md).

#include "py_convert.h"
#include "py_document.h"
#include "py_simulation.h"

#include "version.h"

#include <pybind11/pybind11.h>

namespace py = pybind11;

PYBIND11_MODULE(keyswarm, m)
{
    m.doc() = "Keyswarm: keyframed particle effects. Documents, the engine, and its renderer.";
    m.attr("__version__") = ks::versionString().toStdString();
    ks::python::registerErrors(m);
    ks::python::bindDocument(m);
    ks::python::bindSimulation(m);
}
