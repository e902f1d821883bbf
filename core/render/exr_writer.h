#pragma once

#include <QByteArray>
#include <QString>

namespace ks::render {

struct ExrPasses;

/// Encodes a premultiplied linear RGBA float frame (row-major from the top row, width * height * 4
/// values, e.g. SplatRenderer::linearFrame()) as an OpenEXR image: one part, scan lines, channels
/// R G B A as half floats (each value rounded to the nearest half), ZIP compression (lossless),
/// Rec. 709 primaries. The bytes are a pure function of the pixels. Empty with a message in *error
/// when the size is not a frame or the encoder fails.
///
/// With `passes` (of the same size) the one part also holds the compositing passes, under names
/// Blender reads as passes of one view layer and Nuke as layers: `Z` (float, Blender "Depth",
/// Nuke depth.Z), `Vector.X`, `Vector.Y`, `Vector.Z`, `Vector.W` (float; Blender's Vector pass:
/// X, Y the motion from the previous frame and Z, W to the next, both the particles' screen motion
/// per frame here, y up) and `Emit.R`, `Emit.G`, `Emit.B` (half, Blender's Emit pass).
QByteArray encodeExr(const float* rgba, int width, int height, QString* error = nullptr,
                     const ExrPasses* passes = nullptr);

/// The same, written to `path` atomically (see writeFileAtomically).
bool writeExr(const float* rgba, int width, int height, const QString& path, QString* error = nullptr,
              const ExrPasses* passes = nullptr);

} // namespace ks::render
