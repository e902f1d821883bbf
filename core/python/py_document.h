#pragma once

// Python's headers first: they name a struct member `slots`, which Qt defines as a macro.
#include <pybind11/pybind11.h>

// The document side of `import keyswarm` (private to the Python module): a Document owns a Scene
// and the folder its assets resolve against; Items and Item lists are views of it by id, so an
// item reached through a list stays the same item when others are added or removed.

#include "document/change_event.h"
#include "document/scene.h"

#include <QDir>
#include <QString>

#include <memory>

namespace ks::python {

namespace py = pybind11;

struct DocumentState
{
    doc::Scene scene;
    QDir baseDir;
    QString path; ///< "" for a new document
};
using DocumentPtr = std::shared_ptr<DocumentState>;

/// One item (or the settings), or a group of its fields ("hold" of a keyframe): attributes are the
/// fields' keys.
struct ItemRef
{
    DocumentPtr doc;
    doc::ItemKind kind = doc::ItemKind::Settings;
    std::uint32_t id = 0;
    QString prefix; ///< "" for the item itself, "hold" for its hold fields
};

/// The items of one kind.
struct ItemList
{
    DocumentPtr doc;
    doc::ItemKind kind = doc::ItemKind::Force;
};

void bindDocument(py::module_& m);

} // namespace ks::python
