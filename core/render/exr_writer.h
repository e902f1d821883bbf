#pragma once

#include <QByteArray>
#include <QString>

namespace ks::render {

/// Encodes a premultiplied linear RGBA float frame (row-major from the top row, width * height * 4
/// values, e.g. SplatRenderer::linearFrame()) as an OpenEXR image: one part, scan lines, channels
/// R G B A as half floats (each value rounded to the nearest half), ZIP compression (lossless),
/// Rec. 709 primaries. The bytes are a pure function of the pixels. Empty with a message in *error
/// when the size is not a frame or the encoder fails.
QByteArray encodeExr(const float* rgba, int width, int height, QString* error = nullptr);

/// The same, written to `path` atomically (see writeFileAtomically).
bool writeExr(const float* rgba, int width, int height, const QString& path, QString* error = nullptr);

} // namespace ks::render
