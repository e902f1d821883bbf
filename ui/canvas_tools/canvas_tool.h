#pragma once

#include "document/document.h"

#include <QPalette>
#include <QPointF>
#include <QString>
#include <QTransform>

#include <cstdint>
#include <optional>

class QGraphicsScene;
class QKeyEvent;
class QMouseEvent;
class QUndoCommand;

namespace ks::ui {

/// What a canvas tool may ask of the canvas: the view (pixels <-> scene units, y up), the
/// document, the selected shape and a place to draw its overlay. The canvas implements it; a tool
/// never reaches into the canvas otherwise (Glaxnimate's tools, Inkscape's ToolBase).
class ToolHost
{
public:
    virtual ~ToolHost() = default;
    virtual doc::Document* document() const = 0;
    /// Scene point (y up) under a widget position, and back.
    virtual QPointF sceneAt(QPointF widgetPos) const = 0;
    virtual QPointF widgetAt(QPointF scenePos) const = 0;
    virtual double unitsPerPixel() const = 0;
    virtual std::optional<std::uint32_t> selectedShapeId() const = 0;
    virtual void selectShapeId(std::optional<std::uint32_t> id) = 0;
    /// The topmost shape under a scene point.
    virtual std::optional<std::uint32_t> shapeUnder(QPointF scenePos) const = 0;
    /// Shape-local (before placement) to scene, for drawn shapes.
    virtual QTransform placementTransform(std::uint32_t shapeId) const = 0;
    /// Pushes a command on the undo stack; a DocumentError becomes an editRejected message and
    /// false (the command is deleted).
    virtual bool pushCommand(QUndoCommand* command) = 0;
    virtual void reject(const QString& message) = 0;
    virtual void say(const QString& message) = 0;
    /// Asks for the overlay to be drawn again (CanvasTool::drawOverlay).
    virtual void overlayChanged() = 0;
    /// The tool is done; the canvas goes back to Select.
    virtual void toolFinished() = 0;
    virtual QPalette toolPalette() const = 0;
    /// A scene point snapped to the grid, nodes (not those of `exceptShape`), the frame and guides
    /// while snapping is on (Snapper); the point itself otherwise.
    virtual QPointF snapped(QPointF scenePos, std::optional<std::uint32_t> exceptShape = std::nullopt) const = 0;
};

/// One canvas tool: it gets the canvas's mouse and key events while active, owns its drag state,
/// and ends each gesture by pushing one undo command (or one merged gesture). Handlers return
/// true when they used the event.
class CanvasTool
{
public:
    explicit CanvasTool(ToolHost& host) : m_host(host) {}
    virtual ~CanvasTool() = default;
    CanvasTool(const CanvasTool&) = delete;
    CanvasTool& operator=(const CanvasTool&) = delete;

    virtual bool mousePress(QMouseEvent* event) = 0;
    virtual bool mouseMove(QMouseEvent* event) = 0;
    virtual bool mouseRelease(QMouseEvent* event) = 0;
    virtual bool mouseDoubleClick(QMouseEvent* event) = 0;
    virtual bool keyPress(QKeyEvent* event) = 0;
    /// Whether the tool takes this key before the window's shortcuts (Delete over selected nodes).
    virtual bool wantsKey(const QKeyEvent* event) const = 0;
    /// Adds the tool's overlay items (draft path, nodes, handles) to a freshly built scene.
    virtual void drawOverlay(QGraphicsScene* scene) = 0;
    /// Drops any unfinished work (tool switched away, document reset).
    virtual void cancel() = 0;

protected:
    ToolHost& host() const { return m_host; }

private:
    ToolHost& m_host;
};

} // namespace ks::ui
