#include "importers/svg_colors.h"

#include "importers/svg_document.h"

#include <QImage>
#include <QPainter>
#include <QSvgRenderer>

#include <algorithm>
#include <cmath>

namespace ks::importers {

geometry::ColorRaster svgColorRaster(const SvgDef& def, int longerSide)
{
    const SvgDocument doc = openSvg(def);
    QSvgRenderer& renderer = *doc.renderer;
    const QRectF viewBox = doc.viewBox;

    const double longer = std::max(viewBox.width(), viewBox.height());
    const int w = std::max(1, static_cast<int>(std::lround(viewBox.width() / longer * longerSide)));
    const int h = std::max(1, static_cast<int>(std::lround(viewBox.height() / longer * longerSide)));
    QImage image(w, h, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::transparent);
    {
        QPainter painter(&image);
        painter.setRenderHint(QPainter::Antialiasing);
        renderer.setViewBox(viewBox);
        renderer.render(&painter, QRectF(0, 0, w, h));
    }
    image.convertTo(QImage::Format_RGBA8888);

    geometry::ColorRaster raster;
    raster.width = w;
    raster.height = h;
    raster.pixels.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
    std::array<double, 4> sum{0, 0, 0, 0};
    double painted = 0.0;
    for (int j = 0; j < h; ++j) {
        const uchar* row = image.constScanLine(j);
        for (int i = 0; i < w; ++i) {
            auto& px = raster.pixels[static_cast<std::size_t>(j) * static_cast<std::size_t>(w) + static_cast<std::size_t>(i)];
            std::copy(row + 4 * i, row + 4 * i + 4, px.begin());
            if (px[3] == 0)
                continue;
            for (std::size_t c = 0; c < 4; ++c)
                sum[c] += px[c];
            painted += 1.0;
        }
    }
    if (painted > 0.0)
        for (std::size_t c = 0; c < 4; ++c)
            raster.fallback[c] = static_cast<std::uint8_t>(std::lround(sum[c] / painted));
    // svgImport's frame: x in viewBox units, y = top + bottom - svgY (y up).
    const double sx = w / viewBox.width(), sy = h / viewBox.height();
    raster.toPixel = {sx, 0.0, -viewBox.left() * sx, 0.0, -sy, viewBox.bottom() * sy};
    return raster;
}

} // namespace ks::importers
