#include "importers/image_targets.h"

#include "geometry/ring_nesting.h"
#include "geometry/shape_error.h"
#include "geometry/shape_fit.h"
#include "geometry/shape_validation.h"
#include "importers/import_error.h"
#include "base/rng.h"

#include <QBuffer>
#include <QColor>
#include <QImage>
#include <QImageReader>
#include <cmath>
#include <numeric>
#include <unordered_map>

namespace ks::importers {
namespace {

std::string nameOf(const ImageTargetDef& def)
{
    return def.data.isEmpty() ? "image " + def.file.toStdString() : std::string("image data");
}

QImage load(const ImageTargetDef& def)
{
    const std::string name = nameOf(def);
    if (!(def.threshold > 0.0 && def.threshold <= 1.0))
        throw ImportError(name + ": threshold must be in (0, 1]");
    if (def.stride < 1)
        throw ImportError(name + ": stride must be at least 1");
    if (!std::isfinite(def.margin) || def.margin < 0.0)
        throw ImportError(name + ": margin must be >= 0");
    QImage image;
    if (!def.data.isEmpty()) {
        QByteArray bytes = def.data;
        QBuffer buffer(&bytes);
        QImageReader reader(&buffer);
        image = reader.read();
        if (image.isNull())
            throw ImportError(name + ": cannot decode (" + reader.errorString().toStdString() + ")");
    } else {
        QImageReader reader(def.file);
        image = reader.read();
        if (image.isNull())
            throw ImportError(name + ": cannot read (" + reader.errorString().toStdString() + ")");
    }
    return image.convertToFormat(QImage::Format_RGBA8888);
}

/// Channel value of one RGBA8888 pixel.
double valueOf(const uchar* px, ImageChannel channel)
{
    const double r = px[0] / 255.0, g = px[1] / 255.0, b = px[2] / 255.0, a = px[3] / 255.0;
    const double luma = 0.2126 * r + 0.7152 * g + 0.0722 * b; // Rec. 709 weights on the stored values
    switch (channel) {
    case ImageChannel::Alpha:
        return a;
    case ImageChannel::Luminance:
        return luma * a;
    case ImageChannel::Darkness:
        return 1.0 - (luma * a + (1.0 - a));
    }
    return 0.0;
}

std::vector<char> insideMask(const QImage& image, const ImageTargetDef& def)
{
    const int w = image.width(), h = image.height();
    std::vector<char> mask(static_cast<std::size_t>(w) * h);
    for (int y = 0; y < h; ++y) {
        const uchar* row = image.constScanLine(y);
        for (int x = 0; x < w; ++x)
            mask[static_cast<std::size_t>(y) * w + x] =
                valueOf(row + 4 * x, def.channel) >= def.threshold ? 1 : 0;
    }
    return mask;
}

/// Pixel frame: pixel (x, row) has its centre at (x + 0.5, h - row - 0.5); the image is [0,w]x[0,h].
geometry::FitTransform frameOf(const ImageTargetDef& def, int w, int h)
{
    if (def.sceneRect.empty)
        return {};
    const geometry::Bounds image{geometry::Point(0, 0), geometry::Point(w, h), false};
    try {
        return geometry::fitTransform(image, def.sceneRect, def.margin);
    } catch (const geometry::ShapeError& e) {
        throw ImportError(nameOf(def) + ": " + e.what());
    }
}

} // namespace

ImageTargets imageTargets(const ImageTargetDef& def)
{
    const QImage image = load(def);
    const int w = image.width(), h = image.height();
    const std::vector<char> mask = insideMask(image, def);
    std::vector<std::uint32_t> picked;
    if (def.count > 0) {
        std::vector<std::uint32_t> inside;
        for (std::size_t i = 0; i < mask.size(); ++i)
            if (mask[i])
                inside.push_back(static_cast<std::uint32_t>(i));
        if (def.count > inside.size()) {
            throw ImportError(nameOf(def) + ": asks for " + std::to_string(def.count) + " targets but only " +
                              std::to_string(inside.size()) + " pixels pass the threshold");
        }
        // Partial Fisher-Yates with the counter-based RNG, then back to row-major order.
        for (std::size_t i = 0; i < def.count; ++i) {
            const std::uint64_t bits = sim::randomBits(def.seed, i, sim::RandomPurpose::ImageSampling, 0);
            const std::size_t j = i + static_cast<std::size_t>(bits % (inside.size() - i));
            std::swap(inside[i], inside[j]);
        }
        picked.assign(inside.begin(), inside.begin() + static_cast<std::ptrdiff_t>(def.count));
        std::sort(picked.begin(), picked.end());
    } else {
        for (int y = 0; y < h; y += def.stride)
            for (int x = 0; x < w; x += def.stride)
                if (mask[static_cast<std::size_t>(y) * w + x])
                    picked.push_back(static_cast<std::uint32_t>(y * w + x));
    }
    if (picked.empty())
        throw ImportError(nameOf(def) + ": no pixel passes the threshold");

    const geometry::FitTransform fit = frameOf(def, w, h);
    ImageTargets out;
    out.width = w;
    out.height = h;
    out.pixelSize = fit.scale;
    out.positions.reserve(picked.size());
    out.colours.reserve(picked.size());
    for (const std::uint32_t i : picked) {
        const int x = static_cast<int>(i % static_cast<std::uint32_t>(w));
        const int y = static_cast<int>(i / static_cast<std::uint32_t>(w));
        out.positions.push_back(fit.apply(geometry::Point(x + 0.5, h - y - 0.5)));
        const uchar* px = image.constScanLine(y) + 4 * x;
        out.colours.push_back({px[0] / 255.0f, px[1] / 255.0f, px[2] / 255.0f, px[3] / 255.0f});
    }
    return out;
}

geometry::Shape imageShape(const ImageTargetDef& def)
{
    const QImage image = load(def);
    const int w = image.width(), h = image.height();
    const std::vector<char> mask = insideMask(image, def);
    // Padded grid of pixel centres, y up: g(gx, gy) is pixel (gx - 1, row h - gy) and 0 outside.
    const int gw = w + 2, gh = h + 2;
    auto g = [&](int gx, int gy) -> bool {
        if (gx < 1 || gy < 1 || gx > w || gy > h)
            return false;
        return mask[static_cast<std::size_t>(h - gy) * w + (gx - 1)] != 0;
    };
    // Crossing points are edge midpoints of the centre grid, keyed on the doubled lattice
    // (2gx+1, 2gy) for horizontal edges and (2gx, 2gy+1) for vertical ones.
    auto key = [&](int dx2, int dy2) { return static_cast<std::int64_t>(dy2) * (2 * gw + 2) + dx2; };
    std::unordered_map<std::int64_t, std::int64_t> next;
    std::unordered_map<std::int64_t, geometry::Point> where;
    for (int cy = 0; cy + 1 < gh; ++cy) {
        for (int cx = 0; cx + 1 < gw; ++cx) {
            // Corners counter-clockwise: b0 (cx,cy), b1 (cx+1,cy), b2 (cx+1,cy+1), b3 (cx,cy+1).
            const bool b[4] = {g(cx, cy), g(cx + 1, cy), g(cx + 1, cy + 1), g(cx, cy + 1)};
            if (b[0] == b[1] && b[1] == b[2] && b[2] == b[3])
                continue;
            const int mid[4][2] = {{2 * cx + 1, 2 * cy},
                                   {2 * cx + 2, 2 * cy + 1},
                                   {2 * cx + 1, 2 * cy + 2},
                                   {2 * cx, 2 * cy + 1}};
            // Walking the cell CCW, a segment starts where we leave the inside (edge k: b[k] in,
            // b[k+1] out) and ends at the next edge where we come back in; that keeps the inside on
            // the left of every segment (outer rings CCW, holes CW) and joins diagonal pixels.
            for (int k = 0; k < 4; ++k) {
                if (!(b[k] && !b[(k + 1) % 4]))
                    continue;
                int e = (k + 1) % 4;
                while (!(!b[e] && b[(e + 1) % 4]))
                    e = (e + 1) % 4;
                const std::int64_t from = key(mid[k][0], mid[k][1]);
                const std::int64_t to = key(mid[e][0], mid[e][1]);
                next[from] = to;
                where[from] = geometry::Point(0.5 * mid[k][0] - 0.5, 0.5 * mid[k][1] - 0.5);
                where[to] = geometry::Point(0.5 * mid[e][0] - 0.5, 0.5 * mid[e][1] - 0.5);
            }
        }
    }
    if (next.empty())
        throw ImportError(nameOf(def) + ": no pixel passes the threshold");

    const geometry::FitTransform fit = frameOf(def, w, h);
    // Grid point (gx, gy) is the centre of pixel column gx - 1, i.e. x = gx - 0.5 in pixel units.
    std::vector<std::int64_t> starts;
    starts.reserve(next.size());
    for (const auto& [from, to] : next)
        starts.push_back(from);
    std::sort(starts.begin(), starts.end()); // ring order independent of hash iteration order
    std::unordered_map<std::int64_t, char> used;
    std::vector<geometry::Ring> rings;
    for (const std::int64_t s : starts) {
        if (used.count(s))
            continue;
        geometry::Ring ring;
        std::int64_t k = s;
        while (!used.count(k)) {
            used[k] = 1;
            const geometry::Point& p = where[k];
            ring.points.push_back(fit.apply(p));
            const auto it = next.find(k);
            if (it == next.end())
                break;
            k = it->second;
        }
        rings.push_back(std::move(ring));
    }
    try {
        return geometry::normalized(geometry::shapeFromNestedRings(std::move(rings)));
    } catch (const geometry::ShapeError& e) {
        throw ImportError(nameOf(def) + ": " + e.what());
    }
}

} // namespace ks::importers
