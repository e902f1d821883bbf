#include "sprite_frame_pool.h"

namespace ks::ui {

SpriteFramePool::SpriteFramePool(std::size_t spares) : m_shelf(std::make_shared<Shelf>())
{
    m_shelf->capacity = spares;
}

std::shared_ptr<SpriteFrame> SpriteFramePool::acquire()
{
    std::unique_ptr<SpriteFrame> frame;
    {
        std::lock_guard lock(m_shelf->mutex);
        if (!m_shelf->frames.empty()) {
            frame = std::move(m_shelf->frames.back());
            m_shelf->frames.pop_back();
        }
    }
    if (!frame)
        frame = std::make_unique<SpriteFrame>();
    std::weak_ptr<Shelf> home = m_shelf;
    return std::shared_ptr<SpriteFrame>(frame.release(), [home](SpriteFrame* released) {
        std::unique_ptr<SpriteFrame> owned(released);
        if (const std::shared_ptr<Shelf> shelf = home.lock()) {
            std::lock_guard lock(shelf->mutex);
            if (shelf->frames.size() < shelf->capacity)
                shelf->frames.push_back(std::move(owned));
        }
    });
}

std::size_t SpriteFramePool::spares() const
{
    std::lock_guard lock(m_shelf->mutex);
    return m_shelf->frames.size();
}

} // namespace ks::ui
