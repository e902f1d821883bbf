#pragma once

#include "sim/particle_buffer.h"
#include "sim/scene_def.h"
#include "sim/validation_error.h"
#include "sim/world_state.h"

#include <cstdint>
#include <functional>
#include <memory>

namespace ks::sim {

class TargetCache;

struct WorldOptions
{
    int threads = 1; ///< worker threads for step(); results are identical for any count
    /// false runs every chunk through the pass-based kernels instead of the fused one-pass kernel
    /// (fused_kernel.h); the results are identical either way, which is what tests check with it.
    bool fusedKernels = true;
    /// Shared by the worlds of one editing session (an edit builds a new World): sampled targets
    /// and assignments are found there instead of computed again. Null: nothing is kept.
    std::shared_ptr<TargetCache> targets = nullptr;
};

/// Owns and steps the whole simulation (DESIGN §3): sources, forces, keyframes over one
/// ParticleBuffer, with a fixed step h = 1 / (fps * substeps) and semi-implicit Euler.
class World
{
public:
    /// Validates `def` (throws ValidationError naming the field) and builds the state at step 0.
    explicit World(SceneDef def, WorldOptions opts = {});
    ~World();
    World(World&&) noexcept;
    World& operator=(World&&) noexcept;

    /// Throws ValidationError for the first bad parameter of `def`.
    static void validate(const SceneDef& def);

    /// Advances one step. Throws ValidationError (naming the keyframe field) when a keyframe
    /// cannot activate on the state it meets: a shape the geometry rejects, or a density keyframe
    /// whose selection has fewer particles than its areas need. The world is then unchanged
    /// except for that keyframe's runtime info; fix the def and rebuild. Throws base::Interrupted
    /// (base/interrupt.h) when the process was interrupted, at the step's start or from inside its
    /// long stages (sampling, assignment, plausibility); the world is then only fit to be dropped.
    void step();
    /// Steps until currentStep() == step; a step in the past re-simulates from step 0.
    void advanceTo(std::int64_t step);
    /// Back to the state at step 0.
    void reset();
    std::int64_t currentStep() const;
    /// Seconds per step, h.
    double stepSeconds() const;

    const ParticleBuffer& particles() const;
    const SceneDef& def() const;

    WorldState saveState() const;
    /// Continues from a checkpoint of a world with the same def (throws std::invalid_argument
    /// when it does not fit).
    void restoreState(const WorldState& state);
    /// 64-bit hash of the state (step, every particle array, keyframe runtime).
    std::uint64_t stateHash() const;

    void setThreadCount(int threads);
    int threadCount() const;

    /// Runtime info of keyframe `id` (selected particles, destinations, phase); nullptr for an
    /// unknown id. Filled at activation.
    const KeyframeTargets* keyframeTargets(std::uint32_t id) const;
    /// Plausibility and path-smoothness figures of keyframe `id` so far (paper §6, issue 6);
    /// nullptr for an unknown id.
    const KeyframeDiagnostics* keyframeDiagnostics(std::uint32_t id) const;

    /// Called once per step after integration with the buffer, the step just finished and h:
    /// the place for constraints that act on the integrated state (obstacles, issue 6). It must be
    /// deterministic and keep the particle count; it is not part of the def and not saved.
    using StepHook = std::function<void(ParticleBuffer& particles, std::int64_t step, double h)>;
    void setStepHook(StepHook hook);

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace ks::sim
