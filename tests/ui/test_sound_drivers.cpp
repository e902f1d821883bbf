// Sound drivers in the real editor (issue 28): the turbulence strength's key button, right-clicked,
// offers "Drive with Sound…"; the dialog, clicked and typed into, sets the driver in one undo step
// (the saved file holds it, undo gives the original bytes back); the driven field shows it is
// driven and cannot be typed into; "Edit Driver…", "Bake to Keys" (the keys sim::bakeAudioDriver
// gives, and a scene built from them moves its particles exactly as the driven one) and "Remove
// Driver" are one step each; without a soundtrack the action is disabled and says to import audio
// first; a sound that cannot be decoded refuses the bake with the field's JSON path; a source's
// colour (four components) is driven through one Min and one Max box per component.
#include "audio/audio_analysis.h"
#include "audio/audio_decoder.h"
#include "document/scene_builder.h"
#include "document/scene_reader.h"
#include "document/soundtrack.h"
#include "driver_preview.h"
#include "graph_editor/graph_editor.h"
#include "graph_editor/graph_view.h"
#include "inspector.h"
#include "item_selection.h"
#include "key_button.h"
#include "sim/audio_driver.h"
#include "sim/world.h"
#include "sound_driver_dialog.h"
#include "sound_files.h"
#include "timeline_test.h"

#include <QAbstractSpinBox>
#include <QComboBox>
#include <QContextMenuEvent>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QJsonArray>
#include <QMenu>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <cmath>
#include <numbers>

using namespace ks;

namespace {

constexpr int kRate = 22'050;

/// 3 s: silence, a 60 Hz hum from 0.5 s to 2 s swelling from quiet to loud, silence.
std::vector<float> hum()
{
    std::vector<float> s(std::size_t(3 * kRate), 0.0f);
    for (auto i = std::size_t(0.5 * kRate); i < std::size_t(2 * kRate); ++i) {
        const double t = double(i) / kRate;
        s[i] = float((0.1 + 0.5 * (t - 0.5)) * std::sin(2.0 * std::numbers::pi * 60.0 * t));
    }
    return s;
}

/// A turbulence force of strength 0.5 over 500 particles; `audio` is a settings.audio object or "".
QByteArray scene(const QByteArray& audio)
{
    return QByteArray(R"({"format": "keyswarm", "version": 2,
        "settings": {"durationFrames": 75, "fps": 30, "substeps": 2, "seed": 3)") +
           (audio.isEmpty() ? QByteArray() : ", \"audio\": " + audio) + R"(},
        "sources": [{"id": 1, "name": "ball", "shape": "ball", "radius": 1, "count": 500}],
        "forces": [{"id": 2, "kind": "turbulence", "name": "wind", "frequency": 1.5, "strength": 0.5}]})";
}

const QByteArray kSong = R"({"file": "hum.wav"})";

/// The particles' positions after every frame of the shot, built from `json` as the CLI does.
std::vector<float> positions(const QByteArray& json, const QDir& baseDir)
{
    sim::WorldOptions options;
    options.threads = 2;
    sim::World world(doc::toSceneDef(doc::SceneReader::read(json), baseDir), options);
    for (int step = 0; step < 75 * 2; ++step)
        world.step();
    const auto& p = world.particles();
    std::vector<float> out(p.x().begin(), p.x().end());
    out.insert(out.end(), p.y().begin(), p.y().end());
    out.insert(out.end(), p.z().begin(), p.z().end());
    return out;
}

} // namespace

class TestSoundDrivers : public testing::TimelineTest
{
    Q_OBJECT

private slots:
    void initTestCase();
    void cleanup() { closeWindow(); }
    void driveTheStrengthWithTheLowBand();
    void aDrivenBoxShowsTheSoundAtThePlayhead();
    void editDriverIsOneStep();
    void theDialogSetsTheBandsWithTheDriver();
    void bakeToKeysGivesTheDriversFrames();
    void removeDriverMakesItPlain();
    void driveASourceColourComponentByComponent();
    void withoutASoundtrackTheActionSaysImportAudio();
    void aSoundThatCannotBeDecodedRefusesTheBake();

private:
    void open(const QByteArray& json);
    ui::KeyButton* strengthKey() { return m_window->inspector()->keyButton(QStringLiteral("strength")); }
    /// Right-clicks the strength's key button (or `key`) and returns the sound menu it pops up.
    QMenu* soundMenu(ui::KeyButton* key = nullptr);
    void choose(QMenu* menu, const char* action);
    ui::SoundDriverDialog* dialog();
    void type(QAbstractSpinBox* box, const QString& text);
    /// Drives the strength with the low band through the menu and the dialog: 0.25 to 3, attack
    /// 0.05 s, release 0.3 s.
    void driveThroughTheDialog();
    QByteArray savedBytes();
    /// The wind force's lane on the timeline.
    ui::TimelineLane lane();
    QJsonValue savedStrength()
    {
        return saved()[QStringLiteral("forces")].toArray()[0].toObject()[QStringLiteral("strength")];
    }
};

void TestSoundDrivers::initTestCase()
{
    prepare();
    ks::testing::writeSound(m_tmp.filePath(QStringLiteral("hum.wav")), hum(), kRate);
}

void TestSoundDrivers::open(const QByteArray& json)
{
    openWindow(json, QStringLiteral("drive.keyswarm"));
    if (QTest::currentTestFailed())
        return;
    m_window->selection()->select(ui::ItemRef{doc::ItemKind::Force, 2});
    QCOMPARE(m_window->inspector()->kind(), doc::ItemKind::Force);
    QVERIFY(strengthKey());
}

QMenu* TestSoundDrivers::soundMenu(ui::KeyButton* key)
{
    if (!key)
        key = strengthKey();
    // The right-click as the window system delivers it: the press, then the context menu event
    // QWidgetWindow makes of it (QTest's mouse events go to the widget, not through the window).
    const QPoint at = key->rect().center();
    QTest::mousePress(key, Qt::RightButton, {}, at);
    QContextMenuEvent context(QContextMenuEvent::Mouse, at, key->mapToGlobal(at));
    QApplication::sendEvent(key, &context);
    QTest::mouseRelease(key, Qt::RightButton, {}, at);
    QMenu* menu = nullptr;
    [&] { QTRY_VERIFY((menu = qobject_cast<QMenu*>(QApplication::activePopupWidget()))); }();
    if (menu)
        [&] { QCOMPARE(menu->objectName(), QStringLiteral("soundDriverMenu")); }();
    return menu;
}

void TestSoundDrivers::choose(QMenu* menu, const char* action)
{
    QVERIFY(menu);
    QAction* a = menu->findChild<QAction*>(QLatin1String(action));
    QVERIFY2(a, action);
    QVERIFY(a->isEnabled());
    QTest::mouseClick(menu, Qt::LeftButton, {}, menu->actionGeometry(a).center());
}

ui::SoundDriverDialog* TestSoundDrivers::dialog()
{
    ui::SoundDriverDialog* d = nullptr;
    [&] {
        QTRY_VERIFY((d = m_window->findChild<ui::SoundDriverDialog*>(QStringLiteral("soundDriverDialog"))) &&
                    d->isVisible());
    }();
    return d;
}

void TestSoundDrivers::type(QAbstractSpinBox* box, const QString& text)
{
    QVERIFY(box);
    QTest::mouseDClick(box, Qt::LeftButton);
    QTest::keyClick(box, Qt::Key_A, Qt::ControlModifier);
    QTest::keyClicks(box, text);
    QTest::keyClick(box, Qt::Key_Tab);
}

void TestSoundDrivers::driveThroughTheDialog()
{
    choose(soundMenu(), "actionDriveWithSound");
    ui::SoundDriverDialog* d = dialog();
    QVERIFY(d);
    QVERIFY(d->findChild<QWidget*>(QStringLiteral("driverBands")));
    auto* signal = d->findChild<QComboBox*>(QStringLiteral("driverSignal"));
    QVERIFY(signal);
    signal->setFocus();
    QTest::keyClick(signal, Qt::Key_Home); // Envelope
    QTest::keyClick(signal, Qt::Key_Down); // Low band
    QCOMPARE(signal->currentData().toString(), QStringLiteral("low"));
    type(d->findChild<QDoubleSpinBox*>(QStringLiteral("driverMin")), QStringLiteral("0.25"));
    type(d->findChild<QDoubleSpinBox*>(QStringLiteral("driverMax")), QStringLiteral("3"));
    type(d->findChild<QDoubleSpinBox*>(QStringLiteral("driverAttack")), QStringLiteral("0.05"));
    type(d->findChild<QDoubleSpinBox*>(QStringLiteral("driverRelease")), QStringLiteral("0.3"));
    auto* buttons = d->findChild<QDialogButtonBox*>();
    QVERIFY(buttons);
    QTest::mouseClick(buttons->button(QDialogButtonBox::Ok), Qt::LeftButton);
    QTRY_VERIFY(!m_window->findChild<ui::SoundDriverDialog*>(QStringLiteral("soundDriverDialog")));
}

ui::TimelineLane TestSoundDrivers::lane()
{
    for (const ui::TimelineLane& l : m_timeline->lanes())
        if (l.kind == ui::TimelineLane::Kind::Force && l.id == 2)
            return l;
    [] { QFAIL("no lane for the force"); }();
    return {};
}

QByteArray TestSoundDrivers::savedBytes()
{
    const QString path = m_tmp.filePath(QStringLiteral("bytes.keyswarm"));
    [&] { QVERIFY(m_window->saveTo(path)); }();
    QFile f(path);
    [&] { QVERIFY(f.open(QIODevice::ReadOnly)); }();
    return f.readAll();
}

void TestSoundDrivers::driveTheStrengthWithTheLowBand()
{
    open(scene(kSong));
    QUndoStack* undo = m_window->document()->undoStack();
    const QByteArray before = savedBytes();
    const int steps = undo->count();
    driveThroughTheDialog();
    QCOMPARE(undo->count(), steps + 1);
    const QJsonObject driver = savedStrength().toObject();
    QCOMPARE(driver[QStringLiteral("audio")].toString(), QStringLiteral("low"));
    QCOMPARE(driver[QStringLiteral("min")].toDouble(), 0.25);
    QCOMPARE(driver[QStringLiteral("max")].toDouble(), 3.0);
    QCOMPARE(driver[QStringLiteral("attack")].toDouble(), 0.05);
    QCOMPARE(driver[QStringLiteral("release")].toDouble(), 0.3);

    // The field says it is driven, by which signal, and cannot be typed into.
    QCOMPARE(strengthKey()->state(), ui::KeyState::Driven);
    QVERIFY2(strengthKey()->toolTip().contains(QStringLiteral("low band")),
             qPrintable(strengthKey()->toolTip()));
    auto* editor = m_window->inspector()->findChild<QWidget*>(QStringLiteral("field:strength"));
    QVERIFY(editor);
    QVERIFY(!editor->isEnabled());
    QVERIFY(editor->toolTip().contains(QStringLiteral("Driven by the sound")));

    undo->undo();
    QCOMPARE(savedBytes(), before);
    QCOMPARE(strengthKey()->state(), ui::KeyState::Plain);
    QVERIFY(m_window->inspector()->findChild<QWidget*>(QStringLiteral("field:strength"))->isEnabled());
}

void TestSoundDrivers::aDrivenBoxShowsTheSoundAtThePlayhead()
{
    // The driven strength's box shows what the sound makes it at the playhead, not the driver's
    // Min, and says which signal drives it.
    open(scene(kSong));
    driveThroughTheDialog();
    const doc::Scene& s = m_window->document()->scene();
    doc::Soundtrack soundtrack(s.settings, m_window->document()->baseDir());
    const sim::AudioDriver driver = *s.forces[0].animations.at("strength").audio;
    const std::vector<sim::DriverValue> expected
        = sim::audioDriverFrames(driver, soundtrack.analysis(QString()).signal(audio::AudioSignal::Low), 30.0);
    auto* editor = m_window->inspector()->findChild<QWidget*>(QStringLiteral("field:strength"));
    QVERIFY(editor);
    auto* box = editor->findChild<QDoubleSpinBox*>();
    auto* driven = editor->findChild<QLabel*>(QStringLiteral("drivenBy"));
    QVERIFY(box && driven);
    QVERIFY(driven->isVisible());
    QVERIFY2(driven->text().contains(QStringLiteral("low band")), qPrintable(driven->text()));
    QVERIFY(!box->isEnabled());
    for (const int frame : {55, 5}) {
        QSpinBox* frameBox = m_timeline->frameBox();
        QTest::mouseClick(frameBox, Qt::LeftButton, {}, QPoint(6, frameBox->height() / 2));
        frameBox->selectAll();
        QTest::keyClicks(frameBox, QString::number(frame));
        QTest::keyClick(frameBox, Qt::Key_Return);
        QTRY_COMPARE(m_window->inspector()->currentFrame(), frame);
        QTRY_VERIFY(!m_window->inspector()->driverPreview()->isAnalysing());
        const double want = expected[static_cast<std::size_t>(frame)][0];
        QTRY_VERIFY2(std::abs(box->value() - want) < 1e-5, qPrintable(QStringLiteral("frame %1: the box shows %2, the sound makes %3")
                                                                             .arg(frame).arg(box->value()).arg(want)));
    }
    QVERIFY(expected[55][0] > 1.0);          // the hum is loud there: far from Min (0.25)
    QVERIFY(std::abs(expected[5][0] - 0.25) < 1e-6); // silence: Min
    // Undone, the field is plain again: its own value, typed into, no "driven by".
    m_window->document()->undoStack()->undo();
    editor = m_window->inspector()->findChild<QWidget*>(QStringLiteral("field:strength"));
    QVERIFY(editor && editor->isEnabled());
    driven = editor->findChild<QLabel*>(QStringLiteral("drivenBy"));
    QVERIFY(!driven || !driven->isVisible());
    QCOMPARE(editor->findChild<QDoubleSpinBox*>()->value(), 0.5);
}

void TestSoundDrivers::theDialogSetsTheBandsWithTheDriver()
{
    // The band cut-offs are the scene's (settings.audio.lowHz / highHz); the dialog edits them with
    // the driver, in one undo step, checked in an order that keeps low below high on the way.
    open(scene(kSong));
    QUndoStack* undo = m_window->document()->undoStack();
    const QByteArray before = savedBytes();
    const int steps = undo->count();
    choose(soundMenu(), "actionDriveWithSound");
    ui::SoundDriverDialog* d = dialog();
    QVERIFY(d);
    auto* low = d->findChild<QDoubleSpinBox*>(QStringLiteral("driverLowHz"));
    auto* high = d->findChild<QDoubleSpinBox*>(QStringLiteral("driverHighHz"));
    auto* bands = d->findChild<QLabel*>(QStringLiteral("driverBands"));
    QVERIFY(low && high && bands);
    // The window system activates the dialog as it opens (offscreen, the test does).
    QApplication::setActiveWindow(d);
    QTRY_VERIFY(d->isActiveWindow());
    QCOMPARE(low->value(), 200.0); // the document's defaults
    QCOMPARE(high->value(), 2000.0);
    QCOMPARE(low->suffix(), QStringLiteral(" Hz"));
    QVERIFY(!low->toolTip().isEmpty());
    auto* ok = d->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok);
    // Low above high: said, and OK waits.
    type(low, QStringLiteral("2500"));
    QVERIFY(!ok->isEnabled());
    QVERIFY2(bands->text().contains(QStringLiteral("must")), qPrintable(bands->text()));
    // Both above the old high cut-off: the high one goes first.
    type(high, QStringLiteral("5000"));
    QVERIFY(ok->isEnabled());
    QVERIFY2(bands->text().contains(QStringLiteral("2500")) && bands->text().contains(QStringLiteral("5000")),
             qPrintable(bands->text()));
    QTest::mouseClick(ok, Qt::LeftButton);
    QTRY_VERIFY(!m_window->findChild<ui::SoundDriverDialog*>(QStringLiteral("soundDriverDialog")));
    QCOMPARE(undo->count(), steps + 1);
    const QJsonObject file = saved();
    const QJsonObject audio = file[QStringLiteral("settings")].toObject()[QStringLiteral("audio")].toObject();
    QCOMPARE(audio[QStringLiteral("lowHz")].toDouble(), 2500.0);
    QCOMPARE(audio[QStringLiteral("highHz")].toDouble(), 5000.0);
    QCOMPARE(savedStrength().toObject()[QStringLiteral("audio")].toString(), QStringLiteral("low"));

    // Edit Driver with only the bands changed, back under the old ones (low first this time).
    QTest::mouseClick(strengthKey(), Qt::LeftButton);
    QMenu* menu = nullptr;
    QTRY_VERIFY((menu = qobject_cast<QMenu*>(QApplication::activePopupWidget())));
    choose(menu, "actionEditDriver");
    d = dialog();
    QVERIFY(d);
    QApplication::setActiveWindow(d);
    QTRY_VERIFY(d->isActiveWindow());
    QCOMPARE(d->findChild<QDoubleSpinBox*>(QStringLiteral("driverLowHz"))->value(), 2500.0);
    type(d->findChild<QDoubleSpinBox*>(QStringLiteral("driverLowHz")), QStringLiteral("120"));
    type(d->findChild<QDoubleSpinBox*>(QStringLiteral("driverHighHz")), QStringLiteral("900"));
    QTest::mouseClick(d->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok), Qt::LeftButton);
    QTRY_VERIFY(!m_window->findChild<ui::SoundDriverDialog*>(QStringLiteral("soundDriverDialog")));
    QCOMPARE(undo->count(), steps + 2);
    const QJsonObject audio2 = saved()[QStringLiteral("settings")].toObject()[QStringLiteral("audio")].toObject();
    QCOMPARE(audio2[QStringLiteral("lowHz")].toDouble(), 120.0);
    QCOMPARE(audio2[QStringLiteral("highHz")].toDouble(), 900.0);

    undo->undo();
    const QJsonObject audio3 = saved()[QStringLiteral("settings")].toObject()[QStringLiteral("audio")].toObject();
    QCOMPARE(audio3[QStringLiteral("lowHz")].toDouble(), 2500.0);
    undo->undo();
    QCOMPARE(savedBytes(), before);
}

void TestSoundDrivers::editDriverIsOneStep()
{
    open(scene(kSong));
    driveThroughTheDialog();
    QUndoStack* undo = m_window->document()->undoStack();
    const int steps = undo->count();
    // A driven key button's click opens the same menu.
    QTest::mouseClick(strengthKey(), Qt::LeftButton);
    QMenu* menu = nullptr;
    QTRY_VERIFY((menu = qobject_cast<QMenu*>(QApplication::activePopupWidget())));
    choose(menu, "actionEditDriver");
    ui::SoundDriverDialog* d = dialog();
    QVERIFY(d);
    QCOMPARE(d->driver().signal, std::string("low")); // the driver's values, not a new one's
    QCOMPARE(d->driver().min[0], 0.25);
    type(d->findChild<QDoubleSpinBox*>(QStringLiteral("driverRelease")), QStringLiteral("1.5"));
    QTest::mouseClick(d->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok), Qt::LeftButton);
    QCOMPARE(undo->count(), steps + 1);
    QCOMPARE(savedStrength().toObject()[QStringLiteral("release")].toDouble(), 1.5);
    QCOMPARE(savedStrength().toObject()[QStringLiteral("min")].toDouble(), 0.25);
    undo->undo();
    QCOMPARE(savedStrength().toObject()[QStringLiteral("release")].toDouble(), 0.3);
}

void TestSoundDrivers::bakeToKeysGivesTheDriversFrames()
{
    open(scene(kSong));
    driveThroughTheDialog();
    const QJsonObject drivenDoc = saved();
    QByteArray driven = savedBytes();
    // A driver has no keys to drag: no diamond on the timeline, no curve in the graph editor.
    QVERIFY(lane().animationKeys.isEmpty());
    QVERIFY(lane().fields.isEmpty());
    QTRY_VERIFY(m_window->graphEditor()->view()->channels().isEmpty());
    QUndoStack* undo = m_window->document()->undoStack();
    const int steps = undo->count();
    choose(soundMenu(), "actionBakeDriver");
    QCOMPARE(undo->count(), steps + 1);
    QVERIFY(m_window->inspector()->lastError().isEmpty());

    // The keys are the ones the engine's own bake gives for this soundtrack on this scene's frames.
    const doc::Scene s = doc::SceneReader::read(driven);
    const audio::AudioAnalysis analysis =
        audio::analyseAudio(audio::decodeAudio(m_tmp.filePath(QStringLiteral("hum.wav"))),
                            doc::soundtrackAnalysisSettings(s.settings));
    const sim::Animation expected = sim::bakeAudioDriver(
        {"low", {0.25}, {3.0}, 0.05, 0.3}, analysis.signal(audio::AudioSignal::Low), analysis.fps);
    const QJsonArray keys = savedStrength().toObject()[QStringLiteral("keys")].toArray();
    QVERIFY(keys.size() > 4); // the hum rises: more than its silences' segments
    QCOMPARE(keys.size(), qsizetype(expected.keys.size()));
    for (qsizetype i = 0; i < keys.size(); ++i) {
        const QJsonObject k = keys[i].toObject();
        QCOMPARE(k[QStringLiteral("frame")].toDouble(), expected.keys[std::size_t(i)].time);
        QCOMPARE(k[QStringLiteral("value")].toDouble(), expected.keys[std::size_t(i)].value[0]);
    }
    QVERIFY(!savedStrength().toObject().contains(QStringLiteral("audio")));
    // Ordinary keys now: on the timeline and in the graph editor like any others.
    QCOMPARE(lane().animationKeys.size(), keys.size());
    QCOMPARE(lane().fields.size(), 1);
    QTRY_COMPARE(m_window->graphEditor()->view()->channels().size(), 1);
    QCOMPARE(m_window->graphEditor()->view()->channels().front().animation.keys.size(), expected.keys.size());
    QVERIFY(strengthKey()->state() != ui::KeyState::Driven);
    QVERIFY(m_window->inspector()->findChild<QWidget*>(QStringLiteral("field:strength"))->isEnabled());

    // A scene built from the baked file moves every particle exactly as the driven one.
    const QByteArray baked = savedBytes();
    QVERIFY(baked != driven);
    const QDir dir(m_tmp.path());
    QCOMPARE(positions(baked, dir), positions(driven, dir));

    undo->undo();
    QCOMPARE(saved(), drivenDoc);
}

void TestSoundDrivers::removeDriverMakesItPlain()
{
    open(scene(kSong));
    driveThroughTheDialog();
    QUndoStack* undo = m_window->document()->undoStack();
    const int steps = undo->count();
    choose(soundMenu(), "actionRemoveDriver");
    QCOMPARE(undo->count(), steps + 1);
    QCOMPARE(savedStrength(), QJsonValue(0.25)); // the driver's Min
    QCOMPARE(strengthKey()->state(), ui::KeyState::Plain);
    undo->undo();
    QCOMPARE(savedStrength().toObject()[QStringLiteral("audio")].toString(), QStringLiteral("low"));
}

void TestSoundDrivers::driveASourceColourComponentByComponent()
{
    open(scene(kSong));
    m_window->selection()->select(ui::ItemRef{doc::ItemKind::Source, 1});
    ui::KeyButton* key = m_window->inspector()->keyButton(QStringLiteral("color"));
    QVERIFY(key);
    QUndoStack* undo = m_window->document()->undoStack();
    const QByteArray before = savedBytes();
    const int steps = undo->count();
    choose(soundMenu(key), "actionDriveWithSound");
    ui::SoundDriverDialog* d = dialog();
    QVERIFY(d);
    QVERIFY(!d->findChild<QDoubleSpinBox*>(QStringLiteral("driverMin"))); // one box per component
    const double from[4] = {1.0, 0.0, 0.0, 1.0}; // red in silence
    const double to[4] = {0.0, 0.0, 1.0, 0.5};   // half-transparent blue at the loudest
    for (int i = 0; i < 4; ++i) {
        type(d->findChild<QDoubleSpinBox*>(QStringLiteral("driverMin.%1").arg(i)), QString::number(from[i]));
        type(d->findChild<QDoubleSpinBox*>(QStringLiteral("driverMax.%1").arg(i)), QString::number(to[i]));
    }
    auto* buttons = d->findChild<QDialogButtonBox*>();
    QVERIFY(buttons);
    QTest::mouseClick(buttons->button(QDialogButtonBox::Ok), Qt::LeftButton);
    QTRY_VERIFY(!m_window->findChild<ui::SoundDriverDialog*>(QStringLiteral("soundDriverDialog")));
    QCOMPARE(undo->count(), steps + 1);

    const QJsonObject driver =
        saved()[QStringLiteral("sources")].toArray()[0].toObject()[QStringLiteral("color")].toObject();
    QCOMPARE(driver[QStringLiteral("audio")].toString(), QStringLiteral("low"));
    const QJsonArray min = driver[QStringLiteral("min")].toArray();
    const QJsonArray max = driver[QStringLiteral("max")].toArray();
    QCOMPARE(min.size(), 4);
    QCOMPARE(max.size(), 4);
    for (int i = 0; i < 4; ++i) {
        QCOMPARE(min[i].toDouble(), from[i]);
        QCOMPARE(max[i].toDouble(), to[i]);
    }
    QCOMPARE(key->state(), ui::KeyState::Driven);
    QVERIFY2(key->toolTip().contains(QStringLiteral("(1, 0, 0, 1)")), qPrintable(key->toolTip()));

    // Baked, the colour is ordinary four-component keys; the scene builds from the saved file.
    choose(soundMenu(key), "actionBakeDriver");
    QCOMPARE(undo->count(), steps + 2);
    const QJsonArray keys = saved()[QStringLiteral("sources")]
                                .toArray()[0]
                                .toObject()[QStringLiteral("color")]
                                .toObject()[QStringLiteral("keys")]
                                .toArray();
    QVERIFY(keys.size() >= 2);
    QCOMPARE(keys[0].toObject()[QStringLiteral("value")].toArray().size(), 4);
    undo->undo();
    undo->undo();
    QCOMPARE(savedBytes(), before);
}

void TestSoundDrivers::withoutASoundtrackTheActionSaysImportAudio()
{
    open(scene(QByteArray()));
    const QByteArray before = savedBytes();
    QMenu* menu = soundMenu();
    QVERIFY(menu);
    QAction* drive = menu->findChild<QAction*>(QStringLiteral("actionDriveWithSound"));
    QVERIFY(drive);
    QVERIFY(!drive->isEnabled());
    QVERIFY2(drive->toolTip().contains(QStringLiteral("Import Audio")), qPrintable(drive->toolTip()));
    QTest::mouseClick(menu, Qt::LeftButton, {}, menu->actionGeometry(drive).center());
    QVERIFY(!m_window->findChild<ui::SoundDriverDialog*>());
    menu->close();
    QCOMPARE(savedBytes(), before);
}

void TestSoundDrivers::aSoundThatCannotBeDecodedRefusesTheBake()
{
    QFile junk(m_tmp.filePath(QStringLiteral("junk.wav")));
    QVERIFY(junk.open(QIODevice::WriteOnly));
    junk.write("RIFF\x10\0\0\0WAVEjunk", 16);
    junk.close();
    QByteArray json = scene(R"({"file": "junk.wav"})");
    json.replace(R"("strength": 0.5)", R"("strength": {"audio": "mid", "min": 0, "max": 1})");
    open(json);
    QCOMPARE(strengthKey()->state(), ui::KeyState::Driven);
    const QByteArray before = savedBytes();
    const int steps = m_window->document()->undoStack()->count();
    choose(soundMenu(), "actionBakeDriver");
    QCOMPARE(m_window->document()->undoStack()->count(), steps);
    const QString error = m_window->inspector()->lastError();
    QVERIFY2(error.contains(QStringLiteral("junk.wav")) || error.contains(QStringLiteral("soundtrack")),
             qPrintable(error));
    QVERIFY2(error.contains(QStringLiteral("Strength")) || error.contains(QStringLiteral("strength")),
             qPrintable(error));
    QCOMPARE(savedBytes(), before);
}

QTEST_MAIN(TestSoundDrivers)
#include "test_sound_drivers.moc"
