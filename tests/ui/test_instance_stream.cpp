// The viewport's instance stream in both of its modes: whatever region or buffer a frame went
// into, the vertex array's instanced attributes read exactly the sprites written for it, frame
// after frame (regions in turn, a buffer grown for a larger frame). Runs under Xvfb + Mesa
// (llvmpipe offers GL 4.5, so both modes are available).
#include "instance_stream.h"

#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <QOpenGLFunctions_3_3_Core>
#include <QOpenGLVersionFunctionsFactory>
#include <QOpenGLVertexArrayObject>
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
            QOpenGLVertexArrayObject vao;
            vao.create();
            vao.bind();
            ui::InstanceStream stream(&context, mode);
            QCOMPARE(stream.mode(), mode);
            // Five frames: every region used, and a larger frame that makes the buffer grow.
            const std::size_t counts[] = {1000, 1000, 1000, 1000, 5000};
            for (int frame = 0; frame < 5; ++frame) {
                const std::vector<ui::SpriteInstance> sprites = spritesOfFrame(frame, counts[frame]);
                ui::SpriteInstance* out = stream.begin(sprites.size());
                QVERIFY(out);
                std::copy(sprites.begin(), sprites.end(), out);
                stream.commit();
                GLint buffer = 0;
                gl->glGetVertexAttribiv(1, GL_VERTEX_ATTRIB_ARRAY_BUFFER_BINDING, &buffer);
                void* offset = nullptr;
                gl->glGetVertexAttribPointerv(1, GL_VERTEX_ATTRIB_ARRAY_POINTER, &offset);
                GLint divisor = 0;
                gl->glGetVertexAttribiv(2, GL_VERTEX_ATTRIB_ARRAY_DIVISOR, &divisor);
                QCOMPARE(divisor, 1);
                std::vector<ui::SpriteInstance> read(sprites.size());
                gl->glBindBuffer(GL_ARRAY_BUFFER, static_cast<GLuint>(buffer));
                gl33->glGetBufferSubData(GL_ARRAY_BUFFER, reinterpret_cast<GLintptr>(offset),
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
