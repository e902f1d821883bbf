// Issue 27: Edit > Variations... — the editor's wedge. Lines typed as `keyswarm wedge --vary`
// spells them, Run simulates the combinations on a worker thread (the document untouched), the
// results come back ranked with their scores and thumbnails, Apply sets the chosen one's values as
// one undo step; Cancel stops the run and leaves the document as it was.
#include "document/document.h"
#include "document/examples.h"
#include "document/scene_reader.h"
#include "document/scene_writer.h"
#include "main_window.h"
#include "variations_dialog.h"

#include <QAction>
#include <QComboBox>
#include <QElapsedTimer>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QListWidget>
#include <QMenuBar>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTimer>
#include <QUndoStack>
#include <QtTest>

using namespace ks;

namespace {

/// howdy with few particles, strong turbulence and plausibility tested on its forming keyframe (6,
/// active at 55): an arrival at 58 is implausible.
doc::Scene smallHowdy(int particles)
{
    doc::Scene scene = doc::exampleScene(QStringLiteral("howdy"));
    scene.sources.at(0).def.count = particles;
    for (doc::Force& f : scene.forces)
        if (f.def.kind == sim::ForceKind::Turbulence)
            f.def.strength = 3;
    for (doc::Keyframe& k : scene.keyframes)
        if (k.id == 6)
            k.plausibility.enabled = true;
    return scene;
}

const doc::Keyframe& keyframe(const doc::Scene& scene, std::uint32_t id)
{
    for (const doc::Keyframe& k : scene.keyframes)
        if (k.id == id)
            return k;
    throw std::runtime_error("no keyframe");
}

QPushButton* button(QWidget* dialog, const char* name)
{
    return dialog->findChild<QPushButton*>(QString::fromLatin1(name));
}

void typeLines(QWidget* dialog, const QString& text)
{
    auto* lines = dialog->findChild<QPlainTextEdit*>(QStringLiteral("varyLines"));
    QVERIFY(lines);
    lines->setFocus();
    QTest::keyClicks(lines, text);
}

} // namespace

class TestVariationsDialog : public QObject
{
    Q_OBJECT
private slots:
    void runsRanksAppliesAndUndoes()
    {
        doc::Document document(smallHowdy(500));
        const QByteArray before = doc::SceneWriter::write(document.scene());
        ui::VariationsDialog dialog(&document, doc::exampleDir());
        dialog.show();
        QVERIFY(QTest::qWaitForWindowExposed(&dialog));
        // The same spelling as the wedge; a line at a time, typed.
        typeLines(&dialog, QStringLiteral("keyframes[6].arrival=100,58,120"));
        auto* last = dialog.findChild<QSpinBox*>(QStringLiteral("lastFrame"));
        last->selectAll();
        QTest::keyClicks(last, QStringLiteral("121"));
        auto* rank = dialog.findChild<QComboBox*>(QStringLiteral("rank"));
        QCOMPARE(rank->currentData().toString(), QStringLiteral("plausibility"));

        QSignalSpy finished(&dialog, &ui::VariationsDialog::runFinished);
        QTest::mouseClick(button(&dialog, "runButton"), Qt::LeftButton);
        QVERIFY(dialog.isRunning());
        QVERIFY(!button(&dialog, "runButton")->isEnabled());
        QVERIFY(button(&dialog, "cancelButton")->isEnabled());
        // The document is the dialog's starting point, not its workspace.
        QCOMPARE(doc::SceneWriter::write(document.scene()), before);
        QVERIFY(finished.wait(240000));
        QCOMPARE(finished.at(0).at(0).toBool(), true);
        QCOMPARE(doc::SceneWriter::write(document.scene()), before);

        const auto& results = dialog.results();
        QCOMPARE(results.size(), std::size_t{3});
        for (std::size_t i = 1; i < results.size(); ++i)
            QVERIFY(*results[i - 1].score >= *results[i].score);
        QCOMPARE(results.back().values.value(QStringLiteral("keyframes[6].arrival")).toInt(), 58);
        QVERIFY(5 * *results.back().score < *results[1].score);
        for (const auto& r : results) {
            QCOMPARE(r.thumbnail.size(), QSize(96, 54));
            QCOMPARE(r.score, r.scores.plausibility);
        }
        auto* list = dialog.findChild<QListWidget*>(QStringLiteral("results"));
        QCOMPARE(list->count(), 3);
        QVERIFY(list->item(0)->text().startsWith(QStringLiteral("#1  %1").arg(*results[0].score, 0, 'f', 4)));
        QVERIFY(!list->item(0)->icon().isNull());

        // The same scores, bit for bit, and the same order as `keyswarm wedge` for this document.
        QTemporaryDir cli;
        const QString file = cli.filePath(QStringLiteral("small-howdy.keyswarm"));
        doc::SceneWriter::writeFile(document.scene(), file);
        const QString exe = qEnvironmentVariable("KEYSWARM_EXE");
        QVERIFY2(!exe.isEmpty(), "KEYSWARM_EXE is not set (run through ctest)");
        QProcess wedge;
        wedge.start(exe, {QStringLiteral("wedge"), file, QStringLiteral("-o"), cli.filePath(QStringLiteral("out")),
                          QStringLiteral("--vary"), QStringLiteral("keyframes[6].arrival=100,58,120"),
                          QStringLiteral("--frames"), QStringLiteral("0-121"), QStringLiteral("--size"),
                          QStringLiteral("32x18")});
        QVERIFY(wedge.waitForFinished(240000));
        QCOMPARE(wedge.exitCode(), 0);
        QFile report(cli.filePath(QStringLiteral("out/wedge.json")));
        QVERIFY(report.open(QIODevice::ReadOnly));
        const QJsonArray ranked = QJsonDocument::fromJson(report.readAll()).object().value(QStringLiteral("variations")).toArray();
        QCOMPARE(ranked.size(), qsizetype(3));
        for (qsizetype i = 0; i < ranked.size(); ++i) {
            const auto& mine = results[static_cast<std::size_t>(i)];
            QCOMPARE(ranked[i].toObject().value(QStringLiteral("index")).toInt(), mine.index);
            QCOMPARE(ranked[i].toObject().value(QStringLiteral("score")).toDouble(), *mine.score);
            QCOMPARE(doc::WedgeScores::fromJson(ranked[i].toObject().value(QStringLiteral("scores")).toObject()),
                     mine.scores);
        }

        // Pick the best with the mouse and apply it: one undo step.
        const int best = results[0].values.value(QStringLiteral("keyframes[6].arrival")).toInt();
        QVERIFY(best == 100 || best == 120);
        const QRect cell = list->visualItemRect(list->item(1));
        QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, cell.center());
        QCOMPARE(list->currentRow(), 1);
        const QRect first = list->visualItemRect(list->item(0));
        QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, first.center());
        QCOMPARE(list->currentRow(), 0);
        const int steps = document.undoStack()->count();
        QTest::mouseClick(button(&dialog, "applyButton"), Qt::LeftButton);
        QCOMPARE(document.undoStack()->count(), steps + 1);
        QCOMPARE(keyframe(document.scene(), 6).arrival, double(best));

        QTemporaryDir dir;
        const QString saved = dir.filePath(QStringLiteral("applied.keyswarm"));
        doc::SceneWriter::writeFile(document.scene(), saved);
        QCOMPARE(keyframe(doc::SceneReader::readFile(saved), 6).arrival, double(best));

        document.undoStack()->undo();
        QCOMPARE(doc::SceneWriter::write(document.scene()), before);
    }

    void cancelStopsPromptlyAndLeavesTheDocument()
    {
        doc::Document document(smallHowdy(4000));
        const QByteArray before = doc::SceneWriter::write(document.scene());
        ui::VariationsDialog dialog(&document, doc::exampleDir());
        dialog.show();
        QVERIFY(QTest::qWaitForWindowExposed(&dialog));
        typeLines(&dialog, QStringLiteral("forces[turbulence].strength=0.5:3:40"));
        QSignalSpy finished(&dialog, &ui::VariationsDialog::runFinished);
        QTest::mouseClick(button(&dialog, "runButton"), Qt::LeftButton);
        QVERIFY(dialog.isRunning());
        // The window keeps answering while the worker runs: events are processed, the dialog repaints.
        QTest::qWait(300);
        QVERIFY(dialog.isRunning());
        QElapsedTimer sinceCancel;
        sinceCancel.start();
        QTest::mouseClick(button(&dialog, "cancelButton"), Qt::LeftButton);
        QVERIFY(finished.wait(60000));
        qInfo("cancel to runFinished: %lld ms (logged, not asserted)", static_cast<long long>(sinceCancel.elapsed()));
        QCOMPARE(finished.at(0).at(0).toBool(), false);
        QVERIFY(!dialog.isRunning());
        QVERIFY(dialog.results().empty());
        QVERIFY(dialog.status().contains(QStringLiteral("Cancelled")));
        QVERIFY(!button(&dialog, "applyButton")->isEnabled());
        QVERIFY(button(&dialog, "runButton")->isEnabled());
        QCOMPARE(doc::SceneWriter::write(document.scene()), before);
        QCOMPARE(document.undoStack()->count(), 0);
    }

    void badLinesSayWhyAndRunNothing()
    {
        doc::Document document(smallHowdy(200));
        ui::VariationsDialog dialog(&document, doc::exampleDir());
        dialog.show();
        typeLines(&dialog, QStringLiteral("forces[hurricane].strength=1:2:3"));
        QSignalSpy finished(&dialog, &ui::VariationsDialog::runFinished);
        QTest::mouseClick(button(&dialog, "runButton"), Qt::LeftButton);
        QVERIFY(!dialog.isRunning());
        QVERIFY2(dialog.status().contains(QStringLiteral("forces[hurricane]")), qPrintable(dialog.status()));
        dialog.setVaries({QStringLiteral("keyframes[6].arrival=40")}); // before its activation
        QVERIFY(!dialog.start());
        QVERIFY2(dialog.status().contains(QStringLiteral("keyframes[6].arrival=40")), qPrintable(dialog.status()));
        QCOMPARE(finished.count(), 0);
    }

    void theFieldListStartsALineForTheSelectedItem()
    {
        doc::Document document(smallHowdy(200));
        std::uint32_t turbulence = 0;
        for (const doc::Force& f : document.scene().forces)
            if (f.def.kind == sim::ForceKind::Turbulence)
                turbulence = f.def.id;
        ui::VariationsDialog dialog(&document, doc::exampleDir(), nullptr,
                                    std::pair{doc::ItemKind::Force, turbulence});
        dialog.show();
        auto* fields = dialog.findChild<QComboBox*>(QStringLiteral("fieldList"));
        const int strength = fields->findText(QStringLiteral("Strength"));
        QVERIFY(strength >= 0);
        fields->setCurrentIndex(strength);
        QTest::mouseClick(button(&dialog, "addFieldButton"), Qt::LeftButton);
        auto* lines = dialog.findChild<QPlainTextEdit*>(QStringLiteral("varyLines"));
        const QString line = QStringLiteral("forces[%1].strength=3").arg(turbulence);
        QCOMPARE(lines->toPlainText(), line);
        // Typed on: the current value becomes a range, in the wedge's spelling.
        QTest::keyClicks(lines, QStringLiteral(",1"));
        QCOMPARE(lines->toPlainText(), line + QStringLiteral(",1"));
    }

    void theEditMenuOpensIt()
    {
        QTemporaryDir tmp;
        ui::MainWindow window(tmp.filePath(QStringLiteral("recovery")));
        QAction* action = window.findChild<QAction*>(QStringLiteral("actionVariations"));
        QVERIFY(action);
        QVERIFY(!action->statusTip().isEmpty());
        bool opened = false;
        QTimer::singleShot(0, &window, [&] {
            auto* dialog = window.findChild<ui::VariationsDialog*>(QStringLiteral("VariationsDialog"));
            opened = dialog && dialog->isVisible();
            if (dialog)
                dialog->reject();
        });
        action->trigger();
        QVERIFY(opened);
    }
};

QTEST_MAIN(TestVariationsDialog)
#include "test_variations_dialog.moc"
