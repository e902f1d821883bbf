#include "importers/svg_shape.h"

#include "geometry/shape_error.h"
#include "geometry/shape_validation.h"
#include "importers/import_error.h"
#include "importers/painter_path_shape.h"
#include "importers/svg_document.h"

#include <QPaintDevice>
#include <QPaintEngine>
#include <QPainter>
#include <QPainterPathStroker>
#include <QSvgRenderer>
#include <cmath>

namespace ks::importers {
namespace {

/// A paint engine that draws nothing and remembers the area of every filled primitive, already
/// mapped by the painter's full transform. Claiming every feature keeps QPainter from emulating
/// transforms or brushes, so primitives arrive untransformed with their state intact.
class RecordingEngine : public QPaintEngine
{
public:
    RecordingEngine(bool outlineStrokes, double tolerance, double minOpacity, bool keepCurves = false)
        : QPaintEngine(QPaintEngine::AllFeatures), m_outlineStrokes(outlineStrokes), m_tolerance(tolerance),
          m_minOpacity(minOpacity), m_keepCurves(keepCurves)
    {}

    bool begin(QPaintDevice*) override { return true; }
    bool end() override { return true; }
    void updateState(const QPaintEngineState&) override {}
    Type type() const override { return QPaintEngine::User; }

    void drawPath(const QPainterPath& path) override { record(path, true); }
    void drawPolygon(const QPointF* points, int count, PolygonDrawMode mode) override
    {
        QPainterPath p;
        p.addPolygon(QPolygonF(QList<QPointF>(points, points + count)));
        if (mode != PolylineMode)
            p.closeSubpath();
        p.setFillRule(mode == OddEvenMode ? Qt::OddEvenFill : Qt::WindingFill);
        record(p, mode != PolylineMode);
    }
    void drawPolygon(const QPoint* points, int count, PolygonDrawMode mode) override
    {
        QList<QPointF> f;
        for (int i = 0; i < count; ++i)
            f.append(points[i]);
        drawPolygon(f.constData(), count, mode);
    }
    void drawRects(const QRectF* rects, int count) override
    {
        for (int i = 0; i < count; ++i) {
            QPainterPath p;
            p.addRect(rects[i]);
            record(p, true);
        }
    }
    void drawEllipse(const QRectF& r) override
    {
        QPainterPath p;
        p.addEllipse(r);
        record(p, true);
    }
    void drawLines(const QLineF* lines, int count) override
    {
        for (int i = 0; i < count; ++i) {
            QPainterPath p(lines[i].p1());
            p.lineTo(lines[i].p2());
            record(p, false);
        }
    }
    void drawPixmap(const QRectF&, const QPixmap&, const QRectF&) override { ++m_images; }
    void drawImage(const QRectF&, const QImage&, const QRectF&, Qt::ImageConversionFlags) override
    {
        ++m_images;
    }

    std::vector<QPainterPath> takeAreas() { return std::move(m_areas); }
    int filled() const { return m_filled; }
    int stroked() const { return m_stroked; }
    int images() const { return m_images; }
    int translucent() const { return m_translucent; }
    /// Why recording stopped ("" while it goes on): exceptions must not cross QtSvg's rendering.
    const std::string& error() const { return m_error; }

private:
    void record(const QPainterPath& path, bool fillable)
    {
        if (!m_error.empty())
            return;
        try {
            recordChecked(path, fillable);
        } catch (const geometry::ShapeError& e) {
            m_error = e.what();
        }
    }

    void recordChecked(const QPainterPath& path, bool fillable)
    {
        QPainter* p = painter();
        const QTransform t = p->combinedTransform();
        const bool visible = p->opacity() > 0.0;
        const QBrush& brush = p->brush();
        bool fills = fillable && visible && brush.style() != Qt::NoBrush &&
                     !(brush.style() == Qt::SolidPattern && brush.color().alpha() == 0);
        const QPen& pen = p->pen();
        bool strokes = visible && pen.style() != Qt::NoPen && pen.brush().style() != Qt::NoBrush &&
                       !(pen.brush().style() == Qt::SolidPattern && pen.color().alpha() == 0);
        // Opacity as drawn: the element's (and its groups') opacity times a solid colour's alpha.
        auto opacityOf = [p](const QBrush& b) {
            return p->opacity() * (b.style() == Qt::SolidPattern ? b.color().alphaF() : 1.0);
        };
        if (fills && opacityOf(brush) < m_minOpacity) {
            fills = false;
            ++m_translucent;
        }
        if (strokes && opacityOf(pen.brush()) < m_minOpacity) {
            strokes = false;
            ++m_translucent;
        }
        if (fills) {
            ++m_filled;
            // Curves kept (Object to Path) are mapped as they are: an affine map of a cubic is the
            // cubic of the mapped control points.
            m_areas.push_back(m_keepCurves ? t.map(path) : t.map(flattenedPath(path, m_tolerance / scaleOf(t), m_budget)));
        } else if (strokes) {
            ++m_stroked;
        }
        // A filled element's stroke widens its outline the way it is drawn.
        if (!strokes || !m_outlineStrokes)
            return;
        QPainterPathStroker stroker(pen);
        if (pen.isCosmetic()) { // width in device units: stroke after transforming
            stroker.setWidth(std::max(1.0, pen.widthF()));
            m_areas.push_back(stroker.createStroke(flattenedPath(t.map(path), m_tolerance, m_budget)));
        } else {
            stroker.setCurveThreshold(m_tolerance / scaleOf(t));
            m_areas.push_back(t.map(stroker.createStroke(flattenedPath(path, m_tolerance / scaleOf(t), m_budget))));
        }
    }

    static double scaleOf(const QTransform& t)
    {
        const double s = std::sqrt(std::abs(t.determinant()));
        return s > 0.0 && std::isfinite(s) ? s : 1.0;
    }

    bool m_outlineStrokes;
    double m_tolerance;
    double m_minOpacity;
    bool m_keepCurves;
    int m_translucent = 0;
    SegmentBudget m_budget; // for all of the file's paths together
    std::string m_error;
    std::vector<QPainterPath> m_areas;
    int m_filled = 0;
    int m_stroked = 0;
    int m_images = 0;
};

class RecordingDevice : public QPaintDevice
{
public:
    RecordingDevice(QSizeF size, bool outlineStrokes, double tolerance, double minOpacity, bool keepCurves = false)
        : m_size(size), m_engine(outlineStrokes, tolerance, minOpacity, keepCurves)
    {}
    QPaintEngine* paintEngine() const override { return &m_engine; }
    RecordingEngine& engine() { return m_engine; }

protected:
    int metric(PaintDeviceMetric m) const override
    {
        switch (m) {
        case PdmWidth:
            return std::max(1, static_cast<int>(std::ceil(m_size.width())));
        case PdmHeight:
            return std::max(1, static_cast<int>(std::ceil(m_size.height())));
        case PdmWidthMM:
            return std::max(1, static_cast<int>(m_size.width() * 25.4 / 96.0));
        case PdmHeightMM:
            return std::max(1, static_cast<int>(m_size.height() * 25.4 / 96.0));
        case PdmNumColors:
            return 0x7fffffff;
        case PdmDepth:
            return 32;
        case PdmDpiX:
        case PdmDpiY:
        case PdmPhysicalDpiX:
        case PdmPhysicalDpiY:
            return 96;
        case PdmDevicePixelRatio:
            return 1;
        case PdmDevicePixelRatioScaled:
            return static_cast<int>(QPaintDevice::devicePixelRatioFScale());
        }
        return 0;
    }

private:
    QSizeF m_size;
    mutable RecordingEngine m_engine;
};

} // namespace

SvgImport svgImport(const SvgDef& def)
{
    if (!(def.flattenTolerance > 0.0) || !std::isfinite(def.flattenTolerance)) {
        const std::string name = def.data.isEmpty() ? "SVG file " + def.file.toStdString() : std::string("SVG data");
        throw ImportError(name + ": flattenTolerance must be a positive number");
    }
    if (!(def.minOpacity >= 0.0 && def.minOpacity <= 1.0)) {
        const std::string name = def.data.isEmpty() ? "SVG file " + def.file.toStdString() : std::string("SVG data");
        throw ImportError(name + ": minOpacity must be between 0 and 1");
    }
    const SvgDocument doc = openSvg(def);
    const std::string& name = doc.name;
    QSvgRenderer& renderer = *doc.renderer;
    const QRectF viewBox = doc.viewBox;

    RecordingDevice device(viewBox.size(), def.outlineStrokes, def.flattenTolerance, def.minOpacity);
    {
        QPainter painter(&device);
        // Map the viewBox onto itself: shape coordinates are viewBox units.
        renderer.setViewBox(viewBox);
        renderer.render(&painter, viewBox);
    }
    RecordingEngine& engine = device.engine();
    SvgImport result;
    result.filledElements = engine.filled();
    result.strokedElements = engine.stroked();
    if (engine.stroked() > 0 && !def.outlineStrokes) {
        result.notes << QStringLiteral(
                            "%1 stroke-only element(s) ignored (enable outlineStrokes to use them)")
                            .arg(engine.stroked());
    }
    if (engine.translucent() > 0)
        result.notes << QStringLiteral("%1 fill(s) or stroke(s) below minOpacity %2 left out")
                            .arg(engine.translucent())
                            .arg(def.minOpacity);
    if (engine.images() > 0)
        result.notes << QStringLiteral("%1 embedded image(s) ignored").arg(engine.images());
    if (doc.truncatedPaths > 0)
        result.notes << QStringLiteral("%1 path(s) cut short by Qt's SVG reader: invalid path data, or more than "
                                       "32767 elements in one path (split such a path into several)")
                            .arg(doc.truncatedPaths);

    // Only what lies inside the viewport is drawn (SVG clips to it; metadata text placed off the
    // page in many Inkscape files must not become a part).
    if (!engine.error().empty())
        throw ImportError(name + ": " + engine.error());
    geometry::Bounds page;
    page.min = {viewBox.left(), viewBox.top()};
    page.max = {viewBox.right(), viewBox.bottom()};
    page.empty = false;
    geometry::UnionResult drawn;
    try {
        std::vector<geometry::FilledRings> areas;
        for (const QPainterPath& path : engine.takeAreas())
            areas.push_back(filledRings(path, def.flattenTolerance));
        drawn = geometry::filledUnion(areas, page);
    } catch (const geometry::ShapeError& e) {
        throw ImportError(name + ": " + e.what());
    }
    result.clipped = drawn.clipped;
    if (result.clipped)
        result.notes << QStringLiteral("area outside the viewBox cut off");
    const double yFlip = viewBox.top() + viewBox.bottom();
    geometry::Shape shape = std::move(drawn.shape);
    for (geometry::PolygonWithHoles& part : shape.parts) {
        for (geometry::Point& p : part.outer.points)
            p.y() = yFlip - p.y();
        for (geometry::Ring& hole : part.holes)
            for (geometry::Point& p : hole.points)
                p.y() = yFlip - p.y();
    }
    if (shape.parts.empty()) {
        std::string why = name + ": no fillable area";
        if (engine.stroked() > 0 && !def.outlineStrokes)
            why += " (only stroke-only elements; enable outlineStrokes)";
        throw ImportError(why);
    }
    try {
        result.shape = geometry::normalized(shape);
    } catch (const geometry::ShapeError& e) {
        throw ImportError(name + ": " + e.what());
    }
    return result;
}

geometry::Shape svgShape(const SvgDef& def)
{
    return svgImport(def).shape;
}

SvgAreas svgAreas(const SvgDef& def)
{
    if (!(def.minOpacity >= 0.0 && def.minOpacity <= 1.0) || !(def.flattenTolerance > 0.0) ||
        !std::isfinite(def.flattenTolerance)) {
        svgImport(def); // refuses the parameters with its own message
        return {};
    }
    const SvgDocument doc = openSvg(def);
    QSvgRenderer& renderer = *doc.renderer;
    const QRectF viewBox = doc.viewBox;
    RecordingDevice device(viewBox.size(), def.outlineStrokes, def.flattenTolerance, def.minOpacity, true);
    {
        QPainter painter(&device);
        renderer.setViewBox(viewBox);
        renderer.render(&painter, viewBox);
    }
    if (!device.engine().error().empty())
        throw ImportError(doc.name + ": " + device.engine().error());
    SvgAreas areas;
    areas.paths = device.engine().takeAreas();
    areas.yFlip = viewBox.top() + viewBox.bottom();
    if (areas.paths.empty())
        throw ImportError(doc.name + ": no fillable area");
    return areas;
}

} // namespace ks::importers
