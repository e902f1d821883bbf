#include "instance_stream.h"

#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <algorithm>
#include <cstddef>

namespace ks::ui {

namespace {

constexpr GLbitfield kPersistentFlags = GL_MAP_WRITE_BIT | GL_MAP_PERSISTENT_BIT | GL_MAP_COHERENT_BIT;
/// How long a region waits for the draw that read it (a draw two frames old: normally done).
constexpr GLuint64 kFenceTimeoutNs = 1'000'000'000;

bool offersBufferStorage(const QOpenGLContext& context)
{
    return context.format().version() >= qMakePair(4, 4) ||
           context.hasExtension(QByteArrayLiteral("GL_ARB_buffer_storage"));
}

} // namespace

InstanceStream::InstanceStream(QOpenGLContext* context, Mode wanted) : m_gl(context->extraFunctions())
{
    if (wanted == Mode::PersistentMapped && offersBufferStorage(*context))
        m_bufferStorage = reinterpret_cast<PFNGLBUFFERSTORAGEPROC>(context->getProcAddress("glBufferStorage"));
    m_mode = m_bufferStorage ? Mode::PersistentMapped : Mode::Orphaning;
    if (m_mode == Mode::Orphaning)
        m_gl->glGenBuffers(static_cast<GLsizei>(m_buffers.size()), m_buffers.data());
    GLint texels = 0;
    m_gl->glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &texels);
    // Persistent regions take a quarter to spare (allocatePersistent), all three in one buffer.
    const auto sprites = static_cast<std::size_t>(std::max(texels, 0)) / 2;
    m_maxSprites = m_mode == Mode::PersistentMapped ? sprites / kRegions * 4 / 5 : sprites;
    m_gl->glGenTextures(1, &m_texture);
}

InstanceStream::~InstanceStream()
{
    releasePersistent();
    m_gl->glDeleteTextures(1, &m_texture);
    if (m_buffers[0] != 0)
        m_gl->glDeleteBuffers(static_cast<GLsizei>(m_buffers.size()), m_buffers.data());
}

SpriteInstance* InstanceStream::begin(std::size_t count)
{
    m_count = count;
    const std::size_t bytes = count * sizeof(SpriteInstance);
    if (m_mode == Mode::PersistentMapped) {
        if (bytes > m_regionBytes)
            allocatePersistent(bytes);
        if (m_mapped) {
            m_region = (m_region + 1) % kRegions;
            if (GLsync& fence = m_fences[static_cast<std::size_t>(m_region)]) {
                m_gl->glClientWaitSync(fence, GL_SYNC_FLUSH_COMMANDS_BIT, kFenceTimeoutNs);
                m_gl->glDeleteSync(fence);
                fence = nullptr;
            }
            return reinterpret_cast<SpriteInstance*>(m_mapped + m_region * m_regionBytes);
        }
        // GL refused the persistent mapping: stream through orphaned buffers from now on.
        m_mode = Mode::Orphaning;
        m_gl->glGenBuffers(static_cast<GLsizei>(m_buffers.size()), m_buffers.data());
    }
    m_next = (m_next + 1) % static_cast<int>(m_buffers.size());
    m_gl->glBindBuffer(GL_ARRAY_BUFFER, m_buffers[static_cast<std::size_t>(m_next)]);
    m_gl->glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(bytes), nullptr, GL_STREAM_DRAW);
    if (bytes == 0)
        return nullptr;
    return static_cast<SpriteInstance*>(m_gl->glMapBufferRange(
        GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(bytes), GL_MAP_WRITE_BIT | GL_MAP_INVALIDATE_BUFFER_BIT));
}

int InstanceStream::commit(int unit)
{
    if (m_mode == Mode::PersistentMapped) {
        bindTexture(m_buffer, unit);
        return static_cast<int>(static_cast<std::size_t>(m_region) * m_regionBytes / sizeof(SpriteInstance));
    }
    const GLuint buffer = m_buffers[static_cast<std::size_t>(m_next)];
    m_gl->glBindBuffer(GL_ARRAY_BUFFER, buffer);
    if (m_count > 0)
        m_gl->glUnmapBuffer(GL_ARRAY_BUFFER);
    bindTexture(buffer, unit);
    return 0;
}

void InstanceStream::drawn()
{
    if (m_mode != Mode::PersistentMapped || !m_mapped)
        return;
    GLsync& fence = m_fences[static_cast<std::size_t>(m_region)];
    if (fence)
        m_gl->glDeleteSync(fence);
    fence = m_gl->glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
}

void InstanceStream::allocatePersistent(std::size_t bytes)
{
    releasePersistent();
    // A quarter to spare, so a growing particle count does not re-create the buffer every frame;
    // whole sprites, so every region starts aligned.
    const std::size_t sprites = (bytes + bytes / 4) / sizeof(SpriteInstance) + 1;
    m_regionBytes = sprites * sizeof(SpriteInstance);
    const auto total = static_cast<GLsizeiptr>(m_regionBytes * kRegions);
    m_gl->glGenBuffers(1, &m_buffer);
    m_gl->glBindBuffer(GL_ARRAY_BUFFER, m_buffer);
    m_bufferStorage(GL_ARRAY_BUFFER, total, nullptr, kPersistentFlags);
    m_mapped = static_cast<unsigned char*>(m_gl->glMapBufferRange(GL_ARRAY_BUFFER, 0, total, kPersistentFlags));
    if (!m_mapped)
        releasePersistent();
    m_region = 0;
}

void InstanceStream::releasePersistent()
{
    for (GLsync& fence : m_fences) {
        if (fence) {
            m_gl->glClientWaitSync(fence, GL_SYNC_FLUSH_COMMANDS_BIT, kFenceTimeoutNs);
            m_gl->glDeleteSync(fence);
            fence = nullptr;
        }
    }
    if (m_buffer != 0) {
        m_gl->glBindBuffer(GL_ARRAY_BUFFER, m_buffer);
        if (m_mapped)
            m_gl->glUnmapBuffer(GL_ARRAY_BUFFER);
        m_gl->glDeleteBuffers(1, &m_buffer);
    }
    m_buffer = 0;
    m_textureBuffer = 0; // a new buffer may get the deleted one's name
    m_mapped = nullptr;
    m_regionBytes = 0;
}

void InstanceStream::bindTexture(GLuint buffer, int unit)
{
    m_gl->glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + unit));
    m_gl->glBindTexture(GL_TEXTURE_BUFFER, m_texture);
    // Re-pointed only when the buffer changes: orphaning keeps the buffer object, so the texture
    // sees its new storage.
    if (buffer != m_textureBuffer) {
        m_gl->glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, buffer);
        m_textureBuffer = buffer;
    }
    m_gl->glActiveTexture(GL_TEXTURE0); // as Qt's own painting expects it
}

} // namespace ks::ui
