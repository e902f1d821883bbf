#pragma once

#include "document/document.h"

#include <QByteArray>

namespace ks::doc {

/// One item as a fragment of a document, `{"<list key>": [item]}`, the item's JSON exactly as a
/// file holds it (SceneWriter's item functions): what the editor's clipboard carries.
QByteArray writeItemJson(const Item& item);
/// The item of such a fragment, read and range-checked as a file's item is (DocumentError with its
/// path). References to shapes and sources are not checked: that needs the scene it goes into.
Item readItemJson(const QByteArray& json, const Settings& settings);

} // namespace ks::doc
