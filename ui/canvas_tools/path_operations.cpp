#include "canvas_tools/path_operations.h"

#include "document/commands/item_commands.h"
#include "document/commands/shape_commands.h"
#include "document/document_error.h"
#include "document/scene_builder.h"
#include "geometry/shape_error.h"

#include <QCoreApplication>

#include <algorithm>
#include <memory>

namespace ks::ui {

namespace {

QString tr(const char* text)
{
    return QCoreApplication::translate("PathOperations", text);
}

std::size_t indexOf(const doc::Scene& scene, std::uint32_t id)
{
    const auto it = std::find_if(scene.shapes.begin(), scene.shapes.end(), [id](const doc::Shape& s) { return s.id == id; });
    if (it == scene.shapes.end())
        throw doc::DocumentError(QString(), tr("shape %1 is not in the document").arg(id));
    return static_cast<std::size_t>(it - scene.shapes.begin());
}

/// A drawn shape in scene units with `paths`, keeping what a drawn shape keeps of `from`.
doc::Shape drawnFrom(const doc::Shape& from, geometry::BezierShape paths)
{
    doc::Shape out;
    out.id = from.id;
    out.name = from.name;
    out.origin = doc::ShapeOrigin::Drawn;
    out.paths = std::move(paths);
    out.extrusion = from.extrusion;
    return out;
}

} // namespace

QString booleanName(geometry::BooleanOp op)
{
    switch (op) {
    case geometry::BooleanOp::Union:
        return tr("Union");
    case geometry::BooleanOp::Difference:
        return tr("Difference");
    case geometry::BooleanOp::Intersection:
        return tr("Intersection");
    case geometry::BooleanOp::Exclusion:
        return tr("Exclusion");
    }
    return {};
}

QUndoCommand* booleanCommand(doc::Document* document, const QDir& assetDir, const std::vector<std::uint32_t>& shapes,
                             geometry::BooleanOp op)
{
    if (shapes.size() < 2)
        throw doc::DocumentError(QString(), tr("%1 needs two or more shapes selected (Shift+click or drag a box around them)")
                                                .arg(booleanName(op)));
    const doc::Scene& scene = document->scene();
    std::vector<geometry::BezierShape> operands;
    for (std::uint32_t id : shapes)
        operands.push_back(doc::outlineOf(scene, indexOf(scene, id), assetDir));
    geometry::BezierShape result;
    try {
        result = geometry::booleanOf(op, operands);
    } catch (const geometry::ShapeError& e) {
        throw doc::DocumentError(QString(), tr("%1: %2").arg(booleanName(op), QString::fromStdString(e.what())));
    }
    if (result.paths.empty())
        throw doc::DocumentError(QString(), tr("%1 leaves nothing: the shapes have no area in common").arg(booleanName(op)));
    const doc::Shape& first = scene.shapes[indexOf(scene, shapes.front())];
    return new doc::CombineShapes(document, shapes, drawnFrom(first, std::move(result)), booleanName(op));
}

QUndoCommand* objectToPathCommand(doc::Document* document, const QDir& assetDir,
                                  const std::vector<std::uint32_t>& shapes)
{
    const doc::Scene& scene = document->scene();
    auto macro = std::make_unique<doc::CommandList>(tr("Object to Path"));
    for (std::uint32_t id : shapes) {
        const std::size_t i = indexOf(scene, id);
        const doc::Shape& shape = scene.shapes[i];
        if (shape.origin == doc::ShapeOrigin::Drawn)
            continue;
        if (shape.origin == doc::ShapeOrigin::Mesh || shape.origin == doc::ShapeOrigin::Image)
            throw doc::DocumentError(QString(), tr("Object to Path: \u201c%1\u201d is a %2; only text and SVG shapes have outlines to edit")
                                                    .arg(QString::fromStdString(shape.name),
                                                         shape.origin == doc::ShapeOrigin::Mesh ? tr("mesh") : tr("image")));
        macro->add(std::make_unique<doc::ReplaceItem>(document, drawnFrom(shape, doc::outlineOf(scene, i, assetDir)),
                                                      tr("Object to Path")));
    }
    if (macro->empty())
        throw doc::DocumentError(QString(), tr("Object to Path: select a text or SVG shape (drawn shapes are paths already)"));
    return macro.release();
}

} // namespace ks::ui
