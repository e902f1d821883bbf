// The viewport's instance stream in both of its modes: whatever region or buffer a frame went
// into, the buffer texture bound by commit() reads exactly the sprites written for it at the
// first sprite commit() names, frame after frame (regions in turn, a buffer grown for a larger
// frame). Runs under Xvfb + Mesa
// (llvmpipe offers GL 4.5, so both modes are available).
#include "instance_stream.h"

#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <QOpenGLFunctions_3_3_Core>
#include <QOpenGLVersionFunctionsFactory>
#include <QtTest>
#include <algorithm>
#include <cstring>
#include <vector>

using namespace ks;

Q_DECLARE_METATYPE(ks::ui::InstanceStream::Mode)

namespace {

std::vector<ui::SpriteInstance> spritesOfFrame(int frame, std::size_t n)
{
    std::vector<ui::SpriteInstance> out(n);
    for (std::size_t i = 0; i < n; ++i) {
        const float v = static_cast<float>(frame * 100000 + static_cast<int>(i));
        out[i] = {v, -v, 0.5f * v, 0.01f, 0.25f, 0.5f, 0.75f, 1.0f};
    }
    return out;
}

} // namespace

class TestInstanceStream : public QObject
{
    Q_OBJECT

private slots:
    void theAttributesReadWhatWasWritten_data()
    {
        QTest::addColumn<ui::InstanceStream::Mode>("mode");
        QTest::newRow("persistent mapped") << ui::InstanceStream::Mode::PersistentMapped;
        QTest::newRow("orphaning") << ui::InstanceStream::Mode::Orphaning;
    }

    void theAttributesReadWhatWasWritten()
    {
        QFETCH(ui::InstanceStream::Mode, mode);
        QSurfaceFormat format;
        format.setVersion(3, 3);
        format.setProfile(QSurfaceFormat::CoreProfile);
        QOpenGLContext context;
        context.setFormat(format);
        QVERIFY(context.create());
        QOffscreenSurface surface;
        surface.setFormat(context.format());
        surface.create();
        QVERIFY(context.makeCurrent(&surface));
        auto* gl33 = QOpenGLVersionFunctionsFactory::get<QOpenGLFunctions_3_3_Core>(&context);
        QVERIFY(gl33);
        QOpenGLExtraFunctions* gl = context.extraFunctions();
        {
            ui::InstanceStream stream(&context, mode);
            QCOMPARE(stream.mode(), mode);
            QVERIFY(stream.maxSprites() >= 5000);
            // Five frames: every region used, and a larger frame that makes the buffer grow.
            const std::size_t counts[] = {1000, 1000, 1000, 1000, 5000};
            for (int frame = 0; frame < 5; ++frame) {
                const std::vector<ui::SpriteInstance> sprites = spritesOfFrame(frame, counts[frame]);
                ui::SpriteInstance* out = stream.begin(sprites.size());
                QVERIFY(out);
                std::copy(sprites.begin(), sprites.end(), out);
                const int first = stream.commit(1);
                const GLuint buffer = stream.committedBuffer();
                QVERIFY(buffer != 0);
                // The buffer texture on unit 1 reads that buffer.
                gl->glActiveTexture(GL_TEXTURE1);
                GLint bound = 0;
                gl->glGetIntegerv(GL_TEXTURE_BINDING_BUFFER, &bound);
                QVERIFY(bound != 0);
                GLint store = 0;
                gl33->glGetIntegerv(GL_TEXTURE_BUFFER_DATA_STORE_BINDING, &store);
                QCOMPARE(static_cast<GLuint>(store), buffer);
                gl->glActiveTexture(GL_TEXTURE0);
                const auto offset = static_cast<GLintptr>(first) * static_cast<GLintptr>(sizeof(ui::SpriteInstance));
                std::vector<ui::SpriteInstance> read(sprites.size());
                gl->glBindBuffer(GL_ARRAY_BUFFER, buffer);
                gl33->glGetBufferSubData(GL_ARRAY_BUFFER, offset,
                                         static_cast<GLsizeiptr>(read.size() * sizeof(ui::SpriteInstance)),
                                         read.data());
                QVERIFY2(std::memcmp(read.data(), sprites.data(), read.size() * sizeof(ui::SpriteInstance)) == 0,
                         qPrintable(QStringLiteral("frame %1").arg(frame)));
                stream.drawn();
            }
            QCOMPARE(gl->glGetError(), GLenum(GL_NO_ERROR));
        }
        context.doneCurrent();
    }
};

QTEST_MAIN(TestInstanceStream)
#include "test_instance_stream.moc"
