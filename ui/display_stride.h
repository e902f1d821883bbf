#pragma once

#include <cstddef>
#include <deque>

namespace ks::ui {

/// How many of a frame's particles the viewport draws so that a paint reaches the screen within a
/// budget: every stride()-th one, the stride a power of two. It learns the display's cost from the
/// paints it is told of, as a fixed part (clearing, the resolve pass, the window's composition) and
/// a part per drawn sprite, fitted by least squares over the last few sizes of paint (a size seen
/// again averages with its last time); with only one size seen it takes the whole cost as per sprite, which
/// errs towards drawing fewer, and the next paint, of fewer sprites, shows the fixed part. A GPU draws a
/// million sprites well within budget and the stride stays 1; software GL (Mesa's llvmpipe) does not. Growing
/// the subset again needs room to spare, so paints near the budget do not flip between two strides. A subset
/// never holds fewer than `minDrawn` sprites: a frame of up to that many is always drawn whole.
class DisplayStride
{
public:
    DisplayStride(double budgetMs, std::size_t minDrawn);

    /// One paint drew `drawn` sprites and took `ms` from paintGL to the screen.
    void observe(std::size_t drawn, double ms);
    /// Picks the stride for a frame of `total` sprites from what the paints so far cost, and keeps
    /// it (stride()). 1 until a paint was observed.
    std::size_t update(std::size_t total);
    std::size_t stride() const { return m_stride; }
    /// The fitted cost: fixed milliseconds per paint, and milliseconds per drawn sprite.
    double fixedMs() const;
    double perSpriteMs() const;
    /// Forgets the paints seen (the window was resized, say) and draws every sprite again.
    void reset();

private:
    struct Paint
    {
        double drawn = 0.0;
        double ms = 0.0;
    };
    void fit();

    double m_budgetMs;
    std::size_t m_minDrawn;
    std::deque<Paint> m_paints; // one per size, the latest last
    double m_fixedMs = 0.0;
    double m_perSpriteMs = 0.0;
    std::size_t m_stride = 1;
};

} // namespace ks::ui
