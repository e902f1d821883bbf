#pragma once

// Python's headers first: they name a struct member `slots`, which Qt defines as a macro.
#include <pybind11/pybind11.h>

// Between Python objects and the JSON values the document's fields read and write, and the
// exceptions scripts see (private to the Python module).

#include <QJsonValue>
#include <QString>

namespace ks::python {

namespace py = pybind11;

/// A JSON value as Python: null -> None, numbers -> int or float, arrays -> list, objects -> dict.
py::object toPython(const QJsonValue& value);
/// A Python value as JSON: None, bool, int, float (NumPy scalars too), str, sequences, dicts.
/// Throws TypeError (at `where`) for anything else.
QJsonValue toJson(const py::handle& value, const QString& where);

QString toQString(const py::handle& value);
py::str toPy(const QString& text);

/// Registers keyswarm.DocumentError (a ValueError) and the translation of the engine's bad-input
/// exceptions (DocumentError, ValidationError, ImportError, ShapeError) into it, with the command
/// line's one-line messages; base::Interrupted becomes KeyboardInterrupt.
void registerErrors(py::module_& m);

/// Makes sure a QGuiApplication exists (text shapes need fonts): an offscreen one unless the
/// process already has an application or QT_QPA_PLATFORM says otherwise.
void ensureApplication();

} // namespace ks::python
