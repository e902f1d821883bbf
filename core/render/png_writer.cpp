#include "render/png_writer.h"

#include "render/atomic_file.h"

#include <QBuffer>
#include <QDir>
#include <QImageWriter>

#if defined(KEYSWARM_HAVE_LIBDEFLATE)
#include <libdeflate.h>
#endif
#include <zlib.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <memory>

namespace ks::render {

namespace {

bool setError(QString* error, const QString& message)
{
    if (error)
        *error = message;
    return false;
}

QByteArray encodeWithQt(const QImage& image, int level, QString* error)
{
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    QImageWriter writer(&buffer, "png");
    // Qt 6.4's PNG handler reads the compression option on a 0..100 scale; measured, value
    // 10 L + 5 gives zlib level L (5 is stored, 15 is level 1, 95 is level 9).
    writer.setCompression(level * 10 + 5);
    if (!writer.write(image)) {
        setError(error, writer.errorString());
        return {};
    }
    return bytes;
}

void putBigEndian(QByteArray& out, quint32 v)
{
    const char bytes[4] = {char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
    out.append(bytes, 4);
}

/// Appends a PNG chunk: length, type, data, CRC-32 of type + data.
void putChunk(QByteArray& out, const char type[4], const char* data, qsizetype size)
{
    putBigEndian(out, static_cast<quint32>(size));
    const qsizetype crcStart = out.size();
    out.append(type, 4);
    out.append(data, size);
    const uLong crc = crc32(0L, reinterpret_cast<const Bytef*>(out.constData() + crcStart),
                            static_cast<uInt>(size + 4));
    putBigEndian(out, static_cast<quint32>(crc));
}

/// PNG scanlines with filter type 2 (Up): each byte minus the byte above. One fixed filter keeps
/// the cost at one subtraction per byte (libpng's adaptive choice tries five filters per row),
/// and smooth smoke varies slowly from row to row.
std::vector<unsigned char> filterUp(const QImage& image, int channels)
{
    const int width = image.width();
    const int height = image.height();
    const std::size_t rowBytes = static_cast<std::size_t>(width) * channels;
    std::vector<unsigned char> raw((rowBytes + 1) * height);
    std::vector<unsigned char> previous(rowBytes, 0), current(rowBytes);
    for (int y = 0; y < height; ++y) {
        const uchar* in = image.constScanLine(y);
        if (channels == 4) {
            std::memcpy(current.data(), in, rowBytes);
        } else {
            for (int x = 0; x < width; ++x)
                std::memcpy(&current[static_cast<std::size_t>(x) * 3], in + 4 * x, 3);
        }
        unsigned char* out = &raw[y * (rowBytes + 1)];
        out[0] = 2;
        for (std::size_t i = 0; i < rowBytes; ++i)
            out[1 + i] = static_cast<unsigned char>(current[i] - previous[i]);
        std::swap(previous, current);
    }
    return raw;
}

QByteArray deflateZlib(const std::vector<unsigned char>& raw, int level)
{
#if defined(KEYSWARM_HAVE_LIBDEFLATE)
    // libdeflate is about twice as fast as zlib at equal ratio. A compressor per thread and level,
    // reused: allocating one costs more than compressing a small frame.
    struct Free
    {
        void operator()(libdeflate_compressor* c) const { libdeflate_free_compressor(c); }
    };
    thread_local std::array<std::unique_ptr<libdeflate_compressor, Free>, 10> compressors;
    auto& compressor = compressors[level];
    if (!compressor)
        compressor.reset(libdeflate_alloc_compressor(std::max(level, 1)));
    if (compressor) {
        QByteArray out;
        out.resize(static_cast<qsizetype>(libdeflate_zlib_compress_bound(compressor.get(), raw.size())));
        const std::size_t size =
            libdeflate_zlib_compress(compressor.get(), raw.data(), raw.size(), out.data(), out.size());
        if (size > 0) {
            out.resize(static_cast<qsizetype>(size));
            return out;
        }
    }
#endif
    uLongf size = compressBound(static_cast<uLong>(raw.size()));
    QByteArray out;
    out.resize(static_cast<qsizetype>(size));
    if (compress2(reinterpret_cast<Bytef*>(out.data()), &size, raw.data(), static_cast<uLong>(raw.size()), level) !=
        Z_OK)
        return {};
    out.resize(static_cast<qsizetype>(size));
    return out;
}

QByteArray encodeFast(const QImage& image, int level)
{
    const bool alpha = image.format() == QImage::Format_RGBA8888;
    const int channels = alpha ? 4 : 3;
    const QByteArray idat = deflateZlib(filterUp(image, channels), level);
    if (idat.isEmpty())
        return {};

    QByteArray png;
    png.reserve(idat.size() + 64);
    png.append("\x89PNG\r\n\x1a\n", 8);
    QByteArray ihdr;
    putBigEndian(ihdr, static_cast<quint32>(image.width()));
    putBigEndian(ihdr, static_cast<quint32>(image.height()));
    // bit depth 8, colour type 6 (RGBA) or 2 (RGB), deflate, adaptive filtering, no interlace
    const char rest[5] = {8, char(alpha ? 6 : 2), 0, 0, 0};
    ihdr.append(rest, 5);
    putChunk(png, "IHDR", ihdr.constData(), ihdr.size());
    // The pixels are sRGB-encoded (linearToSrgb8); say so, perceptual intent.
    const char intent = 0;
    putChunk(png, "sRGB", &intent, 1);
    putChunk(png, "IDAT", idat.constData(), idat.size());
    putChunk(png, "IEND", nullptr, 0);
    return png;
}

} // namespace

QByteArray encodePng(const QImage& image, QString* error, int compression)
{
    if (image.isNull()) {
        setError(error, QStringLiteral("no image to encode"));
        return {};
    }
    const int level = std::clamp(compression, 0, 9);
    if (image.format() == QImage::Format_RGBA8888 || image.format() == QImage::Format_RGBX8888) {
        QByteArray bytes = encodeFast(image, level);
        if (!bytes.isEmpty())
            return bytes;
    }
    return encodeWithQt(image, level, error);
}

bool writePng(const QImage& image, const QString& path, QString* error, int compression)
{
    QString encodeError;
    const QByteArray bytes = encodePng(image, &encodeError, compression);
    if (bytes.isEmpty())
        return setError(error, QStringLiteral("cannot write '%1': %2").arg(QDir::toNativeSeparators(path), encodeError));
    // The same path as PLY and VDB, so a full disk says why ("No space left on device"), not
    // Qt's "Unknown error".
    return writeFileAtomically(path, bytes, error);
}

} // namespace ks::render
