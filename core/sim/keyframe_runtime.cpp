// Keyframe runtime: each step's plan constants (paper §3, DESIGN §3.1), attribute blending, the
// phase changes arrival -> hold -> release, and the per-particle drive arrays derived from the
// keyframes' runtime lists.

#include "sim/world_impl.h"

#include "base/rng.h"
#include "sim/easing.h"
#include "sim/weight.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace ks::sim {

namespace {

const EasingDef kLinearEasing;

} // namespace

SlotParams World::Impl::travelParams(const KeyframeDef& d, std::int64_t k) const
{
    SlotParams sp;
    const std::int64_t N = d.arrival - k;
    const double u = static_cast<double>(k + 1 - d.activation) / static_cast<double>(d.arrival - d.activation);
    sp.mode = SlotMode::Travel;
    sp.detour = d.plausibility.enabled && d.plausibility.detour > 0.0;
    sp.s = static_cast<float>(weightAt(d.weight, u));
    sp.nh = static_cast<float>(static_cast<double>(N) * h);
    const double Nd = static_cast<double>(N);
    sp.c2 = static_cast<float>(2.0 / (h * h * Nd * (Nd + 1.0)));
    if (d.arriveAtRest && N >= 2) {
        // Accelerations a_m = A + m B for the remaining steps m = 0..N-1 of semi-implicit
        // Euler meet both x_N = p and v_N = 0:
        //   h^2 (N(N+1)/2 A + (N+1)N(N-1)/6 B) = D = p - x - N h v
        //   h   (N A      + N(N-1)/2 B)        = E = -v
        // so A = (N(N-1)/2 D / h^2 - (N+1)N(N-1)/6 E / h) / det, det = N^2 (N^2 - 1) / 12,
        // i.e. A = c2 D + cv v (the discrete twin of 6 (p - x) / T^2 - 4 v / T).
        // The last step (N = 1) can only meet the position and does (plain a_key).
        const double det = Nd * Nd * (Nd * Nd - 1.0) / 12.0;
        sp.c2 = static_cast<float>(Nd * (Nd - 1.0) / 2.0 / (h * h) / det);
        sp.cv = static_cast<float>((Nd + 1.0) * Nd * (Nd - 1.0) / 6.0 / h / det);
    }
    return sp;
}

void World::Impl::blendAttributes(std::size_t index, std::int64_t k)
{
    // Attributes follow the keyframe's weight through the attribute keyframe's easing:
    // w = e(1 - s(u)), from 0 at t0 to 1 at tn (sim/easing.h; linear for the colours of position
    // targets). Blending the remaining distance by (w_next - w_prev) / (1 - w_prev) each step equals
    // lerp(start, target, w) without storing the start values, and lands exactly on the target when
    // w_next = 1. An animated target (issue 25) is its value at the end of this step, so the blend
    // heads for where the target is now and meets its value at arrival.
    const KeyframeDef& d = def.keyframes[index];
    const KeyframeTargets& t = kf[index];
    const bool attribute = d.kind == KeyframeKind::Attribute;
    const AttributeDef& a = d.attributes;
    const EasingDef& easing = attribute ? a.easing : kLinearEasing;
    const double steps = static_cast<double>(d.arrival - d.activation);
    const double wPrev = k == d.activation ? 0.0 : easeAt(easing, 1.0 - weightAt(d.weight, double(k - d.activation) / steps));
    const double wNext = easeAt(easing, 1.0 - weightAt(d.weight, double(k + 1 - d.activation) / steps));
    const float f = wPrev >= 1.0 ? 1.0f : static_cast<float>(std::clamp((wNext - wPrev) / (1.0 - wPrev), 0.0, 1.0));
    const std::size_t m = t.particles.size();
    const bool color = !t.tr.empty();
    const bool rgb = !attribute || a.color || !a.particleColors.empty() || a.animates(AttributeParam::Color);
    std::optional<float> size, vel[3], rgbNow[3], alphaNow;
    if (attribute) {
        if (a.size)
            size = static_cast<float>(*a.size);
        if (a.velocity)
            for (int c = 0; c < 3; ++c)
                vel[c] = static_cast<float>((*a.velocity)[c]);
        for (const AttributeAnimation& anim : a.animations) {
            const AnimationValue v = anim.curve.evaluate(static_cast<double>(k + 1));
            const auto at = [&v](int c) { return static_cast<float>(v[static_cast<std::size_t>(c)]); };
            switch (anim.param) {
            case AttributeParam::Color:
                if (!a.particleColors.empty())
                    break; // per-particle colours win over the colour
                for (int c = 0; c < 3; ++c)
                    rgbNow[c] = at(c);
                if (!a.opacity && !a.animates(AttributeParam::Opacity))
                    alphaNow = at(3);
                break;
            case AttributeParam::Opacity: alphaNow = at(0); break;
            case AttributeParam::Size: size = at(0); break;
            case AttributeParam::Velocity:
                for (int c = 0; c < 3; ++c)
                    vel[c] = at(c);
                break;
            }
        }
    }
    if (!color && !size && !vel[0])
        return;
    auto lerp = [f](float& v, float target) { v = f >= 1.0f ? target : v + (target - v) * f; };
    const auto slot = static_cast<std::uint16_t>(index + 1);
    pool->parallelFor(m, 4096, [&](std::size_t b, std::size_t e) {
        for (std::size_t c = b; c < e; ++c) {
            const std::uint32_t i = t.particles[c];
            if (!attribute && drive[i] != slot)
                continue;
            if (color) {
                if (rgb) {
                    lerp(p.r()[i], rgbNow[0] ? *rgbNow[0] : t.tr[c]);
                    lerp(p.g()[i], rgbNow[1] ? *rgbNow[1] : t.tg[c]);
                    lerp(p.b()[i], rgbNow[2] ? *rgbNow[2] : t.tb[c]);
                }
                lerp(p.a()[i], alphaNow ? *alphaNow : t.ta[c]);
            }
            if (size)
                lerp(p.sizes[i], *size);
            if (vel[0]) {
                lerp(p.vx()[i], *vel[0]);
                lerp(p.vy()[i], *vel[1]);
                lerp(p.vz()[i], *vel[2]);
            }
        }
    });
}

void World::Impl::release(std::size_t index, std::int64_t k)
{
    const KeyframeDef& d = def.keyframes[index];
    KeyframeTargets& t = kf[index];
    const auto slot = static_cast<std::uint16_t>(index + 1);
    const bool kick = d.release.kick.squaredNorm() > 0.0 || d.release.kickJitter > 0.0;
    summaryValid = 0;
    for (const std::uint32_t i : t.particles) {
        if (drive[i] != slot)
            continue;
        drive[i] = 0;
        rs[i] = 0.0f;
        pathR[i] = pathDx[i] = pathDy[i] = pathDz[i] = 0.0f;
        if (!kick)
            continue;
        float* v[3] = {&p.vx()[i], &p.vy()[i], &p.vz()[i]};
        for (int a = 0; a < 3; ++a) {
            const double j = 2.0 * uniformDouble(randomBits(def.seed, p.id[i], RandomPurpose::ReleaseKick,
                                                            (static_cast<std::uint64_t>(d.id) << 2) + a)) - 1.0;
            *v[a] += static_cast<float>(d.release.kick[a] + d.release.kickJitter * j);
        }
    }
    (void)k;
    t.phase = KeyframePhase::Done;
}

void World::Impl::rebuildDerived()
{
    const std::size_t n = p.size();
    summaryValid = 0;
    drive.assign(n, 0);
    rs.assign(n, 0.0f);
    tx.assign(n, 0.0f);
    ty.assign(n, 0.0f);
    tz.assign(n, 0.0f);
    for (std::size_t o = 0; o < kf.size(); ++o) {
        const KeyframeTargets& t = kf[o];
        if (def.keyframes[o].kind == KeyframeKind::Attribute)
            continue;
        if (t.phase != KeyframePhase::Travel && t.phase != KeyframePhase::Hold)
            continue;
        for (std::size_t c = 0; c < t.particles.size(); ++c) {
            const std::uint32_t i = t.particles[c];
            drive[i] = static_cast<std::uint16_t>(o + 1);
            rs[i] = pathR[i] > 0.0f ? pathR[i] : rOf(o, i);
            tx[i] = t.tx[c];
            ty[i] = t.ty[c];
            tz[i] = t.tz[c];
        }
        computeTargetSize(o);
        const KeyframeDef& d = def.keyframes[o];
        if (t.phase == KeyframePhase::Travel && d.kind == KeyframeKind::Position
            && d.target.kind == TargetKind::Shape && d.target.morphSource)
            prepareMorph(o);
    }
}

void World::Impl::advancePhases()
{
    // Arrival -> hold (or release), hold -> release, on the state after step `step - 1`.
    for (std::size_t o = 0; o < def.keyframes.size(); ++o) {
        const KeyframeDef& d = def.keyframes[o];
        KeyframeTargets& t = kf[o];
        if (t.phase == KeyframePhase::Travel && step == d.arrival) {
            if (d.kind == KeyframeKind::Attribute) {
                t.phase = KeyframePhase::Done;
            } else if (d.hold.duration > 0) {
                t.phase = KeyframePhase::Hold;
                // Density: hold each particle at its own target point, not the division's.
                if (d.kind == KeyframeKind::Density)
                    rebuildDerived();
                // a_key lands the position, not the velocity: the form holds from the moment of
                // arrival, so the arrival speed is taken out (otherwise the spring overshoots).
                const auto slot = static_cast<std::uint16_t>(o + 1);
                for (const std::uint32_t i : t.particles)
                    if (drive[i] == slot)
                        p.vx()[i] = p.vy()[i] = p.vz()[i] = 0.0f;
            } else {
                release(o, step);
            }
        } else if (t.phase == KeyframePhase::Hold && step == d.arrival + d.hold.duration) {
            release(o, step);
        }
    }
}

} // namespace ks::sim
