#pragma once

#include "sprite_frame.h"

#include <QOpenGLFunctions>
#include <array>
#include <cstddef>

class QOpenGLContext;
class QOpenGLExtraFunctions;

namespace ks::ui {

/// The viewport's per-frame sprite data on its way to GL, without waiting for the GPU and without
/// a second copy on the CPU. With GL 4.4 or ARB_buffer_storage: one persistently and coherently
/// mapped buffer split in three regions, written in turn, each guarded by a fence until the draw
/// that read it has finished. Otherwise: two vertex buffers used in turn, each orphaned
/// (glBufferData with no data) before it is filled, so the driver never stalls on a buffer the GPU
/// still reads. The shader reads the sprites from a buffer texture (RGBA32F, two texels per
/// sprite) by gl_VertexID, not as instanced attributes: software GL (Mesa's llvmpipe) runs its
/// whole vertex pipeline once per instance; a million instanced sprites took 0.78 s in paintGL
/// alone, one plain draw of six vertices per sprite 0.40 s with the rasterizing (idle machine).
class InstanceStream
{
public:
    enum class Mode
    {
        PersistentMapped, ///< glBufferStorage + MAP_PERSISTENT | MAP_COHERENT, triple buffered
        Orphaning,        ///< two VBOs in turn, each re-specified before it is filled
    };

    /// Needs `context` current. `wanted`: persistent mapping when the context offers it (else
    /// orphaning), or orphaning in any case.
    explicit InstanceStream(QOpenGLContext* context, Mode wanted = Mode::PersistentMapped);
    /// Needs the context current.
    ~InstanceStream();
    InstanceStream(const InstanceStream&) = delete;
    InstanceStream& operator=(const InstanceStream&) = delete;

    Mode mode() const { return m_mode; }
    /// The most sprites one frame may hold: what a buffer texture can address here
    /// (GL_MAX_TEXTURE_BUFFER_SIZE), shared by the regions or buffers.
    std::size_t maxSprites() const { return m_maxSprites; }
    /// Where to write `count` (at most maxSprites()) sprites for the next draw (mapped GL memory;
    /// null when GL refuses the mapping). Write exactly `count`, make no GL call, then commit().
    SpriteInstance* begin(std::size_t count);
    /// Binds the written sprites, as the buffer texture, to texture unit `unit`; returns the index
    /// of the frame's first sprite in it (texels 2 first and 2 first + 1 are its first sprite).
    int commit(int unit);
    /// The buffer the last commit() bound (for tests that read it back).
    GLuint committedBuffer() const { return m_textureBuffer; }
    /// After the draw call that read the last commit(): fences its region (persistent mode).
    void drawn();

private:
    void allocatePersistent(std::size_t bytes);
    void releasePersistent();
    void bindTexture(GLuint buffer, int unit);

    QOpenGLExtraFunctions* m_gl = nullptr;
    Mode m_mode = Mode::Orphaning;
    std::size_t m_count = 0; // sprites in the current begin() / commit()
    std::size_t m_maxSprites = 0;
    GLuint m_texture = 0;       // the buffer texture the shader reads
    GLuint m_textureBuffer = 0; // the buffer it reads now

    // Persistent mode.
    static constexpr int kRegions = 3;
    PFNGLBUFFERSTORAGEPROC m_bufferStorage = nullptr;
    GLuint m_buffer = 0;
    unsigned char* m_mapped = nullptr;
    std::size_t m_regionBytes = 0;
    int m_region = 0;
    std::array<GLsync, kRegions> m_fences{};

    // Orphaning mode.
    std::array<GLuint, 2> m_buffers{};
    int m_next = 0;
};

} // namespace ks::ui
