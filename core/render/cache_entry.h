#pragma once

#include <QByteArray>
#include <QString>
#include <optional>

namespace ks::render {

/// A file of a cache folder (its manifest.json or a frame's PLY), as `render --from-cache` and
/// `farm finish` may use it: it must be a regular file and, with any symbolic links followed,
/// inside the folder. A FIFO or a device would block a reader for ever, and a link leading out
/// would make a cache read (and echo the size of) any file on the machine.
struct CacheEntry
{
    QString path;     ///< folder/name as given: what messages show (never the link's target)
    QString resolved; ///< the canonical path inside the folder
    qint64 size = 0;

    /// Checks `name` in `folder`; nothing, with the reason in *reason (no path: "no such file",
    /// "not a regular file (a FIFO)", "leads outside the cache folder..."), when it cannot be used.
    static std::optional<CacheEntry> check(const QString& folder, const QString& name, QString* reason);

    /// check(), then its whole bytes, read from a descriptor opened without following a link and
    /// without blocking, and checked once more (so a file swapped for a FIFO or a link after the
    /// check is refused too). At most `maxBytes`.
    static std::optional<QByteArray> read(const QString& folder, const QString& name, qint64 maxBytes,
                                          QString* reason);
};

} // namespace ks::render
