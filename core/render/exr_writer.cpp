#include "render/exr_writer.h"

#include "render/atomic_file.h"
#include "render/camera.h"
#include "render/exr_passes.h"

// OpenEXR stays inside this file: the public header speaks floats and QByteArray.
#include <Imath/half.h>
#include <OpenEXR/ImfChromaticities.h>
#include <OpenEXR/ImfCompression.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfIO.h>
#include <OpenEXR/ImfOutputFile.h>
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

namespace {

/// The beauty and the passes through the general interface (OutputFile): one part, one scan-line
/// image with every channel.
QByteArray encodeWithPasses(const float* rgba, int width, int height, const ExrPasses& passes, Imf::Header header)
{
    const std::size_t n = static_cast<std::size_t>(width) * height;
    std::vector<Imath::half> beauty(n * 4), emission(n * 3);
    std::vector<float> vectors(n * 4);
    for (std::size_t i = 0; i < n * 4; ++i)
        beauty[i] = Imath::half(rgba[i]);
    for (std::size_t i = 0; i < n * 3; ++i)
        emission[i] = Imath::half(passes.emission[i]);
    for (std::size_t i = 0; i < n; ++i) {
        vectors[i * 4] = vectors[i * 4 + 2] = passes.motion[i * 2];
        vectors[i * 4 + 1] = vectors[i * 4 + 3] = passes.motion[i * 2 + 1];
    }
    Imf::FrameBuffer frame;
    const auto add = [&](const char* name, Imf::PixelType type, char* base, std::size_t size, std::size_t count) {
        header.channels().insert(name, Imf::Channel(type));
        frame.insert(name, Imf::Slice(type, base, size * count, size * count * static_cast<std::size_t>(width)));
    };
    const char* names[] = {"R", "G", "B", "A"};
    for (int c = 0; c < 4; ++c)
        add(names[c], Imf::HALF, reinterpret_cast<char*>(beauty.data() + c), sizeof(Imath::half), 4);
    header.channels().insert("Z", Imf::Channel(Imf::FLOAT));
    frame.insert("Z", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(const_cast<float*>(passes.depth.data())),
                                 sizeof(float), sizeof(float) * static_cast<std::size_t>(width)));
    const char* vectorNames[] = {"Vector.X", "Vector.Y", "Vector.Z", "Vector.W"};
    for (int c = 0; c < 4; ++c)
        add(vectorNames[c], Imf::FLOAT, reinterpret_cast<char*>(vectors.data() + c), sizeof(float), 4);
    const char* emitNames[] = {"Emit.R", "Emit.G", "Emit.B"};
    for (int c = 0; c < 3; ++c)
        add(emitNames[c], Imf::HALF, reinterpret_cast<char*>(emission.data() + c), sizeof(Imath::half), 3);
    MemoryStream stream;
    {
        Imf::OutputFile file(stream, header, 0);
        file.setFrameBuffer(frame);
        file.writePixels(height);
    }
    return stream.take();
}

} // namespace

QByteArray encodeExr(const float* rgba, int width, int height, QString* error, const ExrPasses* passes)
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
        if (passes) {
            const std::size_t n = static_cast<std::size_t>(width) * height;
            if (passes->width != width || passes->height != height || passes->depth.size() != n ||
                passes->motion.size() != n * 2 || passes->emission.size() != n * 3)
                return fail(QStringLiteral("exr: the passes are not %1x%2").arg(width).arg(height));
            return encodeWithPasses(rgba, width, height, *passes, header);
        }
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

bool writeExr(const float* rgba, int width, int height, const QString& path, QString* error, const ExrPasses* passes)
{
    QString problem;
    const QByteArray bytes = encodeExr(rgba, width, height, &problem, passes);
    if (bytes.isEmpty()) {
        if (error)
            *error = QStringLiteral("%1: %2").arg(path, problem);
        return false;
    }
    return writeFileAtomically(path, bytes, error);
}

} // namespace ks::render
