#pragma once

#include "sprite_frame.h"

#include <cstddef>
#include <memory>
#include <mutex>
#include <vector>

namespace ks::ui {

/// Recycles the storage of sprite frames: at a million particles a frame is 32 MB, and a fresh
/// allocation per frame costs page faults on the simulation thread and an unmap on whichever
/// thread drops the last reference (often the UI thread). A frame handed out by acquire() goes
/// back to the pool when its last shared_ptr is released, wherever that happens, and a later
/// acquire() reuses its capacity. The frame in the viewport, the one being filled and the one
/// prepared ahead are distinct objects, so a published frame is never written again.
class SpriteFramePool
{
public:
    /// Keeps at most `spares` released frames for reuse; others are freed.
    explicit SpriteFramePool(std::size_t spares = 3);

    /// A frame to SpriteFrame::fill(): a released one (still holding its old contents, which fill
    /// overwrites without initialising its storage again) when there is one, else a new empty one.
    /// Thread-safe.
    std::shared_ptr<SpriteFrame> acquire();
    /// Released frames waiting for reuse. Thread-safe.
    std::size_t spares() const;

private:
    struct Shelf
    {
        std::mutex mutex;
        std::vector<std::unique_ptr<SpriteFrame>> frames;
        std::size_t capacity = 0;
    };
    std::shared_ptr<Shelf> m_shelf; // frames outliving the pool hold it weakly and are then freed
};

} // namespace ks::ui
