#include "render/png_writer.h"

#include "render/atomic_file.h"

#include <QBuffer>
#include <QImageWriter>

#include <algorithm>

namespace ks::render {

namespace {

bool encodeInto(const QImage& image, QIODevice& device, int compression, QString* error)
{
    if (image.isNull()) {
        if (error)
            *error = QStringLiteral("no image to encode");
        return false;
    }
    QImageWriter writer(&device, "png");
    // Qt 6.4's PNG handler reads the compression option on a 0..100 scale; measured, value
    // 10 L + 5 gives zlib level L (5 is stored, 15 is level 1, 95 is level 9).
    const int level = std::clamp(compression, 0, 9);
    writer.setCompression(level * 10 + 5);
    if (writer.write(image))
        return true;
    if (error)
        *error = writer.errorString();
    return false;
}

} // namespace

bool writePng(const QImage& image, const QString& path, QString* error, int compression)
{
    return writeFileAtomically(
        path,
        [&](QIODevice& device, QString* writeError) {
            return encodeInto(image, device, compression, writeError);
        },
        error);
}

QByteArray encodePng(const QImage& image, QString* error, int compression)
{
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    if (!encodeInto(image, buffer, compression, error))
        return {};
    return bytes;
}

} // namespace ks::render
