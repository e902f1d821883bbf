// The editor says one thing in one way: the playback rate it shows never exceeds the scene's, the
// checkpoint box and the status bar name the same interval, a frame typed while playing is where
// playback goes, and a keyframe time typed past the end extends the scene and says so, as a drag
// past the end does.
#include "document/document.h"
#include "inspector.h"
#include "main_window.h"
#include "playback_controller.h"
#include "timeline.h"

#include <QDoubleSpinBox>
#include <QLabel>
#include <QSpinBox>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

using namespace ks;

namespace {

doc::Scene smokeScene(std::uint64_t particles)
{
    doc::Scene scene;
    scene.settings.durationFrames = 240;
    scene.settings.fps = 30;
    doc::Source s;
    s.def.id = 1;
    s.def.name = "ball";
    s.def.count = particles;
    s.def.radius = 0.3;
    s.def.size = 0.01;
    s.def.velocityJitter = 0.2;
    scene.sources.push_back(s);
    doc::Force f;
    f.def.id = 2;
    f.def.name = "drag";
    f.def.kind = sim::ForceKind::Drag;
    scene.forces.push_back(f);
    return scene;
}

} // namespace

class TestConsistency : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase()
    {
        QVERIFY(m_tmp.isValid());
        QStandardPaths::setTestModeEnabled(true);
    }

    void init()
    {
        m_window = new ui::MainWindow(m_tmp.filePath(QStringLiteral("recovery")));
        m_window->resize(1400, 900);
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window));
        m_window->activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(m_window));
    }

    void cleanup()
    {
        m_window->playback()->pause();
        m_window->document()->undoStack()->setClean();
        delete m_window;
        m_window = nullptr;
    }

    void theShownRateNeverExceedsTheScenes()
    {
        m_window->document()->resetScene(smokeScene(300));
        ui::PlaybackController* playback = m_window->playback();
        playback->play();
        double most = 0.0;
        QElapsedTimer t;
        t.start();
        while (t.elapsed() < 3500) {
            QTest::qWait(50);
            most = std::max(most, playback->shownFps());
        }
        QVERIFY2(most > 0.0, "no rate was shown");
        QVERIFY2(most <= 30.0, qPrintable(QString::number(most)));
    }

    void aFrameTypedWhilePlayingIsWherePlaybackGoes()
    {
        m_window->document()->resetScene(smokeScene(300));
        ui::PlaybackController* playback = m_window->playback();
        playback->play();
        QTest::qWait(300);
        QSpinBox* box = m_window->timeline()->frameBox();
        QTest::mouseDClick(box, Qt::LeftButton, {}, QPoint(8, box->height() / 2));
        box->selectAll();
        // Typed at a person's pace: playback ticks between the keys.
        for (const char c : {'1', '8', '0'}) {
            QTest::keyClick(box, c);
            QTest::qWait(150);
        }
        QCOMPARE(box->text(), QStringLiteral("180"));
        QTest::keyClick(box, Qt::Key_Return);
        QTest::qWait(100);
        QVERIFY2(playback->currentFrame() >= 180 && playback->currentFrame() < 180 + 30,
                 qPrintable(QString::number(playback->currentFrame())));
    }

    void theIntervalBoxAndTheStatusBarAgree()
    {
        // 60,000 particles in a 16 MiB budget: the cache thins its checkpoints.
        auto* budget = m_window->findChild<QSpinBox*>(QStringLiteral("cacheBudget"));
        auto* interval = m_window->findChild<QSpinBox*>(QStringLiteral("cacheInterval"));
        auto* label = m_window->findChild<QLabel*>(QStringLiteral("cacheLabel"));
        QVERIFY(budget && interval && label);
        budget->setValue(16);
        interval->setValue(5);
        m_window->document()->resetScene(smokeScene(60000));
        m_window->playback()->seek(120);
        QVERIFY(QTest::qWaitFor([&] { return label->text().contains(QLatin1String("thinned")); }, 120000));
        const QRegularExpression every(QStringLiteral("every (\\d+) frames"));
        const QString said = every.match(label->text()).captured(1);
        QVERIFY2(!said.isEmpty() && said != QLatin1String("5"), qPrintable(label->text()));
        QVERIFY2(interval->text().contains(QStringLiteral("now %1").arg(said)), qPrintable(interval->text()));
    }

    void aKeyframeArrivalTypedPastTheEndExtendsTheScene()
    {
        QVERIFY(m_window->openExample(QStringLiteral("howdy")));
        m_window->inspector()->showItem(doc::ItemKind::Keyframe, 6);
        auto* arrival = m_window->inspector()->findChild<QWidget*>(QStringLiteral("field:arrival"))->findChild<QDoubleSpinBox*>();
        QVERIFY(arrival);
        arrival->setFocus();
        arrival->selectAll();
        QTest::keyClicks(arrival, QStringLiteral("230"));
        QTest::keyClick(arrival, Qt::Key_Return);
        const doc::Scene& scene = m_window->document()->scene();
        QCOMPARE(scene.findKeyframe(6)->arrival, 230.0);
        QCOMPARE(scene.settings.durationFrames, 230 + 60 + 1); // arrival + the hold of 60, frames from 0
        QCOMPARE(m_window->document()->undoStack()->count(), 1);
        QVERIFY2(m_window->statusBar()->currentMessage().contains(QLatin1String("extended to 291 frames")),
                 qPrintable(m_window->statusBar()->currentMessage()));
        QCOMPARE(m_window->timeline()->frameCount(), 291);
    }

private:
    QTemporaryDir m_tmp;
    ui::MainWindow* m_window = nullptr;
};

QTEST_MAIN(TestConsistency)
#include "test_consistency.moc"
