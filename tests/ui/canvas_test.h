#pragma once
// The editor window the canvas tool tests draw in (pen and nodes, path operations, freehand and
// snapping): the authoring scene without anything on the canvas (only the ball source, out of the
// way at x = -0.5, and the force), real mouse gestures on the canvas's viewport, and the document
// as the editor's own Save writes it.
#include "authoring_fixture.h"
#include "canvas.h"
#include "document/document.h"
#include "document/scene_builder.h"
#include "document/scene_reader.h"
#include "main_window.h"
#include "playback_controller.h"

#include <QFile>
#include <QMouseEvent>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

namespace ks::testing {

/// A test class's base: its initTestCase() calls prepare(), init() openWindow(), cleanup()
/// closeWindow().
class CanvasTest : public QObject
{
protected:
    void prepare()
    {
        QVERIFY(m_tmp.isValid());
        QStandardPaths::setTestModeEnabled(true);
    }

    void openWindow()
    {
        m_window = new ui::MainWindow(m_tmp.filePath(QStringLiteral("recovery")));
        m_window->resize(1400, 900);
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window));
        m_window->activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(m_window));
        doc::Scene s = authoringScene();
        s.shapes.clear();
        s.keyframes.clear();
        s.obstacles.clear();
        std::erase_if(s.sources, [](const doc::Source& src) { return src.fromShape.has_value(); });
        m_window->document()->resetScene(s);
        m_window->playback()->pause();
    }

    void closeWindow()
    {
        undo()->setClean();
        delete m_window;
        m_window = nullptr;
    }

    const doc::Scene& scene() const { return m_window->document()->scene(); }
    QUndoStack* undo() const { return m_window->document()->undoStack(); }
    ui::Canvas* canvas() const { return m_window->canvas(); }
    QPoint at(const geometry::Point& p) const { return canvas()->toWidget(QPointF(p.x(), p.y())); }
    geometry::Point sceneOf(QPoint w) const
    {
        const QPointF p = canvas()->toScene(w);
        return {p.x(), p.y()};
    }
    double unitsPerPixel() const { return canvas()->toScene(QPoint(1, 0)).x() - canvas()->toScene(QPoint(0, 0)).x(); }

    /// A mouse move over `w` with the left button held and these modifiers (QTest::mouseMove has
    /// none).
    static void moveTo(QWidget* w, QPoint to, Qt::KeyboardModifiers modifiers = {})
    {
        QMouseEvent move(QEvent::MouseMove, QPointF(to), w->mapToGlobal(QPointF(to)), Qt::NoButton, Qt::LeftButton,
                         modifiers);
        QCoreApplication::sendEvent(w, &move);
    }
    void dragTo(QPoint to, Qt::KeyboardModifiers modifiers = {}) const { moveTo(canvas()->viewport(), to, modifiers); }
    /// Press, a few moves, release: a drag on the canvas from `from` to `to`.
    void drag(QPoint from, QPoint to, Qt::KeyboardModifiers modifiers = {}) const
    {
        QTest::mousePress(canvas()->viewport(), Qt::LeftButton, modifiers, from);
        for (int i = 1; i <= 4; ++i)
            dragTo(from + (to - from) * i / 4, modifiers);
        QTest::mouseRelease(canvas()->viewport(), Qt::LeftButton, modifiers, to);
    }

    /// Saved with the editor's own Save and read back.
    doc::Scene saved()
    {
        const QString path = m_tmp.filePath(QStringLiteral("saved%1.keyswarm").arg(++m_saves));
        if (!m_window->saveTo(path))
            return {};
        QFile file(path);
        if (!file.open(QIODevice::ReadOnly))
            return {};
        return doc::SceneReader::read(file.readAll());
    }
    double targetArea(const doc::Scene& s, std::size_t shape) const
    {
        return geometry::area(doc::resolveShape(s, shape, QDir::current()).shape);
    }

    QTemporaryDir m_tmp;
    ui::MainWindow* m_window = nullptr;
    int m_saves = 0;
};

} // namespace ks::testing
