#include "render/particle_view.h"

#include "sim/particle_buffer.h"

namespace ks::render {

ParticleView ParticleView::fromBuffer(const sim::ParticleBuffer& buffer)
{
    ParticleView view;
    view.count = buffer.size();
    if (view.count == 0)
        return view;
    view.x = buffer.x().data();
    view.y = buffer.y().data();
    view.z = buffer.z().data();
    view.r = buffer.r().data();
    view.g = buffer.g().data();
    view.b = buffer.b().data();
    view.a = buffer.a().data();
    view.size = buffer.sizes.data();
    view.id = buffer.id.data();
    view.vx = buffer.vx().data();
    view.vy = buffer.vy().data();
    view.vz = buffer.vz().data();
    return view;
}

} // namespace ks::render
