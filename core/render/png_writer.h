#pragma once

#include <QByteArray>
#include <QImage>
#include <QString>

namespace ks::render {

/// Deflate level for frame PNGs. Encoding is the slowest part of an export (see bench_export):
/// level 1 with the Up filter keeps frames within a few percent of what higher levels give on
/// rendered smoke, at a fraction of the time.
inline constexpr int kDefaultPngCompression = 1;

/// Encodes `image` as PNG to `path`, atomically (see writeFileAtomically). `compression` is the
/// deflate level 0..9 (0 = fastest).
bool writePng(const QImage& image, const QString& path, QString* error = nullptr,
              int compression = kDefaultPngCompression);

/// Encodes `image` as PNG into memory. The renderer's formats (RGBX8888 -> 8-bit RGB, RGBA8888 ->
/// 8-bit RGBA, straight alpha) take a fast path: fixed Up filter, libdeflate, one IDAT, an sRGB
/// chunk; the output is a pure function of the pixels. Other formats go through QImageWriter.
QByteArray encodePng(const QImage& image, QString* error = nullptr, int compression = kDefaultPngCompression);

} // namespace ks::render
