#include "display_stride.h"

#include <algorithm>
#include <cmath>

namespace ks::ui {

namespace {

/// Sizes of paint the cost is fitted over: enough to average noise, few enough to follow a change.
constexpr std::size_t kHistory = 8;
/// Growing the subset asks for the prediction to fit this share of the sprites' budget.
constexpr double kGrowShare = 0.6;

std::size_t drawnAt(std::size_t total, std::size_t stride)
{
    return (total + stride - 1) / stride;
}

} // namespace

DisplayStride::DisplayStride(double budgetMs, std::size_t minDrawn)
    : m_budgetMs(budgetMs), m_minDrawn(std::max<std::size_t>(minDrawn, 1))
{}

void DisplayStride::observe(std::size_t drawn, double ms)
{
    if (drawn == 0 || !std::isfinite(ms) || ms < 0.0)
        return;
    // One entry per size of paint, the latest sizes kept: a settled stride repeats one size, and
    // the fit needs the other sizes seen to tell the fixed part from the part per sprite.
    Paint paint{static_cast<double>(drawn), ms};
    const auto same = std::find_if(m_paints.begin(), m_paints.end(),
                                   [&](const Paint& p) { return p.drawn == paint.drawn; });
    if (same != m_paints.end()) {
        paint.ms = 0.5 * (same->ms + ms);
        m_paints.erase(same);
    }
    m_paints.push_back(paint);
    if (m_paints.size() > kHistory)
        m_paints.pop_front();
    fit();
}

void DisplayStride::fit()
{
    double lo = m_paints.front().drawn, hi = lo;
    for (const Paint& p : m_paints) {
        lo = std::min(lo, p.drawn);
        hi = std::max(hi, p.drawn);
    }
    double meanN = 0.0, meanT = 0.0;
    for (const Paint& p : m_paints) {
        meanN += p.drawn;
        meanT += p.ms;
    }
    meanN /= static_cast<double>(m_paints.size());
    meanT /= static_cast<double>(m_paints.size());
    // One size of paint (or sizes too close to tell apart): all of it counts as per sprite.
    if (hi < 1.5 * lo) {
        m_fixedMs = 0.0;
        m_perSpriteMs = meanT / meanN;
        return;
    }
    double sNN = 0.0, sNT = 0.0;
    for (const Paint& p : m_paints) {
        sNN += (p.drawn - meanN) * (p.drawn - meanN);
        sNT += (p.drawn - meanN) * (p.ms - meanT);
    }
    m_perSpriteMs = std::max(sNT / sNN, 0.0);
    m_fixedMs = meanT - m_perSpriteMs * meanN;
    if (m_fixedMs < 0.0) { // noise: a line through the origin instead
        m_fixedMs = 0.0;
        m_perSpriteMs = meanT / meanN;
    }
}

std::size_t DisplayStride::update(std::size_t total)
{
    if (m_paints.empty() || total == 0)
        return m_stride;
    // The sprites get what the fixed part leaves of the budget, but never less than half of it: a
    // display whose fixed part alone is over budget still shows a useful share of the particles.
    const double spriteBudget = std::max(m_budgetMs - m_fixedMs, 0.5 * m_budgetMs);
    const auto cost = [&](std::size_t stride) {
        return m_perSpriteMs * static_cast<double>(drawnAt(total, stride));
    };
    const auto allowed = [&](std::size_t stride) { return drawnAt(total, stride) >= m_minDrawn; };
    std::size_t stride = 1;
    while (allowed(2 * stride) && cost(stride) > spriteBudget)
        stride *= 2;
    while (stride < m_stride && allowed(2 * stride) && cost(stride) > kGrowShare * spriteBudget)
        stride *= 2;
    m_stride = stride;
    return m_stride;
}

double DisplayStride::fixedMs() const
{
    return m_fixedMs;
}

double DisplayStride::perSpriteMs() const
{
    return m_perSpriteMs;
}

void DisplayStride::reset()
{
    m_paints.clear();
    m_fixedMs = 0.0;
    m_perSpriteMs = 0.0;
    m_stride = 1;
}

} // namespace ks::ui
