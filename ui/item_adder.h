#pragma once

#include "document/change_event.h"
#include "document/document.h"
#include "sim/force_def.h"
#include "sim/source_def.h"

#include <QObject>
#include <QString>
#include <functional>
#include <optional>

class QMenu;
class QToolBar;
class QWidget;

namespace ks::ui {

/// Which value an attribute keyframe added from the Add menu blends.
enum class AttributeChoice
{
    Color,
    Opacity,
    Size,
    Velocity
};

/// What the Add menu reads of the editor's state: the playhead and the selected shape.
struct AddContext
{
    std::function<int()> currentFrame;
    std::function<std::optional<std::uint32_t>()> selectedShape;
    /// The area a shape covers as placed (square scene units); unset or nothing: unknown.
    std::function<std::optional<double>(std::uint32_t)> shapeArea;
};

/// The Add menu and toolbar: sources (ball, box, disk, from the selected shape), every force kind,
/// keyframes of every kind (position and density on the selected shape, attribute: colour, opacity,
/// size, velocity) and obstacles (circle, polygon from the selected shape; sphere, box, mesh from
/// the selected mesh shape: solids in 3D). Each new item gets
/// sensible defaults in the middle of the view and is one undo step; sources and forces cover the
/// whole shot (start 0, no end), keyframes start at the playhead; a
/// keyframe whose arrival and hold would pass the end extends the scene in that same step. After
/// it, `added` names the item (the window selects it) and `message` says what happened or why
/// nothing could be added ("Select a shape on the canvas first").
class ItemAdder : public QObject
{
    Q_OBJECT
public:
    ItemAdder(doc::Document* document, AddContext context, QWidget* window);

    /// The "&Add" menu and the "Add" toolbar over the same actions (object names actionAdd...).
    QMenu* createMenu(QWidget* parent);
    QToolBar* createToolBar(QWidget* parent);

    std::optional<std::uint32_t> addSource(sim::SourceShape shape);
    std::optional<std::uint32_t> addSourceFromShape();
    std::optional<std::uint32_t> addForce(sim::ForceKind kind);
    std::optional<std::uint32_t> addPositionKeyframe();
    std::optional<std::uint32_t> addAttributeKeyframe(AttributeChoice choice);
    std::optional<std::uint32_t> addDensityKeyframe();
    std::optional<std::uint32_t> addCircleObstacle();
    std::optional<std::uint32_t> addPolygonObstacle();
    std::optional<std::uint32_t> addSphereObstacle();
    std::optional<std::uint32_t> addBoxObstacle();
    std::optional<std::uint32_t> addMeshObstacle();

signals:
    void added(ks::doc::ItemKind kind, std::uint32_t id);
    void message(const QString& text);

private:
    void createActions(QWidget* window);
    std::optional<std::uint32_t> push(const doc::Item& item, const QString& text);
    std::optional<std::uint32_t> requireShape(const QString& what);

    doc::Document* m_document;
    AddContext m_context;
    QWidget* m_window;
};

/// Pushes `item` as one undo step named `text`. A keyframe whose arrival plus hold passes the
/// scene's end first extends the scene (same undo macro); returns the new duration then.
/// DocumentError when the document refuses the item (nothing pushed).
std::optional<std::int64_t> pushExtendingScene(doc::Document* document, const doc::Item& item,
                                               const QString& text);

} // namespace ks::ui
