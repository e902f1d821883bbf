#include "render/exr_writer.h"

#include "render/atomic_file.h"
#include "render/camera.h"

// OpenEXR stays inside this file: the public header speaks floats and QByteArray.
#include <Imath/half.h>
#include <OpenEXR/ImfChromaticities.h>
#include <OpenEXR/ImfCompression.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIO.h>
#include <OpenEXR/ImfRgbaFile.h>
#include <OpenEXR/ImfStandardAttributes.h>

#include <cstring>
#include <exception>
#include <vector>

namespace ks::render {

namespace {

/// An OpenEXR output stream into memory: the file is built whole, then written atomically, so a
/// failure never leaves a partial .exr under the final name. The encoder seeks back to fill in the
/// line offset table, hence the random-access buffer.
class MemoryStream final : public Imf::OStream
{
public:
    MemoryStream() : Imf::OStream("memory") {}

    void write(const char c[], int n) override
    {
        const std::size_t end = static_cast<std::size_t>(m_position) + static_cast<std::size_t>(n);
        if (end > static_cast<std::size_t>(m_bytes.size()))
            m_bytes.resize(static_cast<qsizetype>(end));
        std::memcpy(m_bytes.data() + m_position, c, static_cast<std::size_t>(n));
        m_position = end;
    }
    std::uint64_t tellp() override { return m_position; }
    void seekp(std::uint64_t pos) override { m_position = pos; }

    QByteArray take() { return std::move(m_bytes); }

private:
    QByteArray m_bytes;
    std::uint64_t m_position = 0;
};

} // namespace

QByteArray encodeExr(const float* rgba, int width, int height, QString* error)
{
    auto fail = [error](const QString& message) {
        if (error)
            *error = message;
        return QByteArray();
    };
    if (width < 1 || height < 1 || width > Camera::kMaxSide || height > Camera::kMaxSide)
        return fail(QStringLiteral("exr: %1x%2 is not a frame size").arg(width).arg(height));
    try {
        Imf::Header header(width, height);
        header.compression() = Imf::ZIP_COMPRESSION;
        // The renderer's colours are linear sRGB / Rec. 709 primaries, white D65.
        Imf::addChromaticities(header, Imf::Chromaticities());
        std::vector<Imf::Rgba> pixels(static_cast<std::size_t>(width) * height);
        for (std::size_t i = 0; i < pixels.size(); ++i) {
            const float* p = rgba + i * 4;
            pixels[i] = Imf::Rgba(Imath::half(p[0]), Imath::half(p[1]), Imath::half(p[2]), Imath::half(p[3]));
        }
        MemoryStream stream;
        {
            // One thread: the file is the same for any thread count anyway, and the export's
            // writer thread already runs beside the renderer.
            Imf::RgbaOutputFile file(stream, header, Imf::WRITE_RGBA, 0);
            file.setFrameBuffer(pixels.data(), 1, static_cast<std::size_t>(width));
            file.writePixels(height);
        } // the destructor writes the line offset table
        return stream.take();
    } catch (const std::exception& e) {
        return fail(QStringLiteral("exr: %1").arg(QString::fromUtf8(e.what())));
    }
}

bool writeExr(const float* rgba, int width, int height, const QString& path, QString* error)
{
    QString problem;
    const QByteArray bytes = encodeExr(rgba, width, height, &problem);
    if (bytes.isEmpty()) {
        if (error)
            *error = QStringLiteral("%1: %2").arg(path, problem);
        return false;
    }
    return writeFileAtomically(path, bytes, error);
}

} // namespace ks::render
