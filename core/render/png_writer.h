#pragma once

#include <QImage>
#include <QString>

namespace ks::render {

/// zlib level for frame PNGs. Rendered smoke is mostly flat background, which level 1 already
/// squeezes well; higher levels cost several times the encoding time for a few percent of size,
/// and encoding is the slowest part of an export (see bench_export).
inline constexpr int kDefaultPngCompression = 1;

/// Encodes `image` as PNG (RGBA when it has an alpha channel, else RGB) to `path`, atomically
/// (see writeFileAtomically). `compression` is the zlib level 0..9.
bool writePng(const QImage& image, const QString& path, QString* error = nullptr,
              int compression = kDefaultPngCompression);

/// Encodes `image` as PNG into memory (for pipelining: encode on one thread, write on another).
QByteArray encodePng(const QImage& image, QString* error = nullptr, int compression = kDefaultPngCompression);

} // namespace ks::render
