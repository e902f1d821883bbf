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
    // Qt's PNG handler takes the zlib level through the compression option (0..9).
    writer.setCompression(std::clamp(compression, 0, 9));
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
