#pragma once

#include "sprite_frame.h"

#include <QOpenGLFunctions>
#include <array>
#include <cstddef>

class QOpenGLContext;
class QOpenGLExtraFunctions;

namespace ks::ui {

/// The viewport's per-frame instance data on its way to GL, without waiting for the GPU and
/// without a second copy on the CPU. With GL 4.4 or ARB_buffer_storage: one persistently and
/// coherently mapped buffer split in three regions, written in turn, each guarded by a fence
/// until the draw that read it has finished. Otherwise: two vertex buffers used in turn, each
/// orphaned (glBufferData with no data) before it is filled, so the driver never stalls on a
/// buffer the GPU still reads. Attributes 1 (x, y, z, radius) and 2 (r, g, b, a) are instanced.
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
    /// Where to write `count` sprites for the next draw (mapped GL memory; null when GL refuses
    /// the mapping). Write exactly `count`, make no GL call, then commit() with the vertex array
    /// bound.
    SpriteInstance* begin(std::size_t count);
    /// Makes the written sprites the instanced attributes of the bound vertex array.
    void commit();
    /// After the draw call that read the last commit(): fences its region (persistent mode).
    void drawn();

private:
    void allocatePersistent(std::size_t bytes);
    void releasePersistent();
    void pointAttributes(GLuint buffer, std::size_t offset);

    QOpenGLExtraFunctions* m_gl = nullptr;
    Mode m_mode = Mode::Orphaning;
    std::size_t m_count = 0; // sprites in the current begin() / commit()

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
