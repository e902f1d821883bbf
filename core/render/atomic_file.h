#pragma once

#include <QByteArray>
#include <QString>

#include <functional>

class QIODevice;

namespace ks::render {

/// Writes a whole file or nothing: the bytes go to a temporary file beside `path` (QSaveFile),
/// which is renamed over `path` only once everything is written. A failure or an interrupted
/// process never leaves a partial file under the final name. On failure returns false with a
/// message naming the file in *error.
bool writeFileAtomically(const QString& path, const QByteArray& bytes, QString* error = nullptr);

/// The same, for writers that stream into a device: `write` returns false (with *error set) to
/// abandon the file.
bool writeFileAtomically(const QString& path, const std::function<bool(QIODevice&, QString*)>& write,
                         QString* error = nullptr);

} // namespace ks::render
