#include "render/render_stop.h"

#include <utility>

namespace ks::render {

RenderStop::RenderStop(std::stop_token token, std::function<void()> atPoint)
    : m_token(std::move(token)), m_atPoint(std::move(atPoint))
{}

bool RenderStop::requested() const
{
    if (!m_token.stop_possible())
        return false;
    if (m_atPoint)
        m_atPoint();
    return m_token.stop_requested();
}

} // namespace ks::render
