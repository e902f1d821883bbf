#pragma once
// The editor window the timeline tests drag in (markers, animation keys, timeline keys, retiming
// gestures): a document written from the test's JSON and opened as a user opens one, the
// timeline at 4 pixels per frame, and the document as the editor's own Save writes it.
#include "document/document.h"
#include "main_window.h"
#include "timeline.h"

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

namespace ks::testing {

/// A test class's base: its initTestCase() calls prepare(), init() openWindow(), cleanup()
/// closeWindow().
class TimelineTest : public QObject
{
protected:
    void prepare()
    {
        QVERIFY(m_tmp.isValid());
        QStandardPaths::setTestModeEnabled(true);
    }

    /// `scene` written to `fileName` in the test's folder and opened in a new editor window.
    void openWindow(const QByteArray& scene, const QString& fileName)
    {
        const QString path = m_tmp.filePath(fileName);
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        f.write(scene);
        f.close();
        m_window = new ui::MainWindow(m_tmp.filePath(QStringLiteral("recovery")));
        m_window->resize(1400, 900);
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window));
        QVERIFY(m_window->openFile(path));
        m_timeline = m_window->timeline();
        m_timeline->setPixelsPerFrame(4.0);
    }

    void closeWindow()
    {
        m_window->document()->undoStack()->setClean();
        delete m_window;
        m_window = nullptr;
    }

    /// The document as saved to disk by the editor.
    QJsonObject saved()
    {
        const QString path = m_tmp.filePath(QStringLiteral("saved.keyswarm"));
        [&] { QVERIFY(m_window->saveTo(path)); }();
        QFile f(path);
        [&] { QVERIFY(f.open(QIODevice::ReadOnly)); }();
        return QJsonDocument::fromJson(f.readAll()).object();
    }

    QTemporaryDir m_tmp;
    ui::MainWindow* m_window = nullptr;
    ui::Timeline* m_timeline = nullptr;
};

} // namespace ks::testing
