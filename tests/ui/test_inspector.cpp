// The inspector is built from the field descriptions: every field of every item kind has its row
// (and none that means nothing for the item), each widget type edits its field with real mouse and
// key events as one undoable command, the wheel never changes an unfocused value, and an edit keeps
// the scroll position.

#include "document/document.h"
#include "document/fields/item_fields.h"
#include "field_coverage_scene.h"
#include "field_editor.h"
#include "inspector.h"
#include "render/srgb.h"

#include <QApplication>
#include <QCheckBox>
#include <QColorDialog>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QTest>
#include <QTimer>
#include <QToolButton>
#include <QUndoStack>

using namespace ks;

namespace {

std::vector<std::pair<doc::ItemKind, std::uint32_t>> everyItem(const doc::Scene& s)
{
    std::vector<std::pair<doc::ItemKind, std::uint32_t>> out{{doc::ItemKind::Settings, 0}};
    for (const auto& x : s.sources) out.emplace_back(doc::ItemKind::Source, x.def.id);
    for (const auto& x : s.forces) out.emplace_back(doc::ItemKind::Force, x.def.id);
    for (const auto& x : s.shapes) out.emplace_back(doc::ItemKind::Shape, x.id);
    for (const auto& x : s.keyframes) out.emplace_back(doc::ItemKind::Keyframe, x.id);
    for (const auto& x : s.obstacles) out.emplace_back(doc::ItemKind::Obstacle, x.def.id);
    return out;
}

/// The last keyframe of a kind (the coverage scene's own, for attribute keyframes).
std::uint32_t keyframeOf(const doc::Scene& s, sim::KeyframeKind kind, bool curve = false)
{
    std::uint32_t id = 0;
    for (const auto& k : s.keyframes)
        if (k.kind == kind && (!curve || k.weight.function == sim::WeightFunction::Curve))
            id = k.id;
    return id;
}

} // namespace

class TestInspector : public QObject
{
    Q_OBJECT

private slots:
    void init()
    {
        m_doc = std::make_unique<doc::Document>(testing::fieldCoverageScene());
        m_inspector = std::make_unique<ui::Inspector>(m_doc.get());
        m_inspector->resize(420, 700);
        m_inspector->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_inspector.get()));
    }
    void cleanup()
    {
        m_inspector.reset();
        m_doc.reset();
    }

    void everyFieldHasItsRowAndNoOther()
    {
        int rows = 0;
        for (const auto& [kind, id] : everyItem(m_doc->scene())) {
            show(kind, id);
            unfoldAll();
            for (const doc::FieldInfo* f : doc::fieldsOf(kind)) {
                if (f->type == doc::FieldType::Custom || (f->fixed && f->type != doc::FieldType::Enum))
                    continue;
                const QString name = QStringLiteral("field:") + QLatin1String(f->key);
                QWidget* row = m_inspector->findChild<QWidget*>(name);
                const bool shown = row && row->isVisibleTo(m_inspector.get());
                // Fields of different kinds may share a key (an obstacle's 2D and 3D centre): the
                // row of that key is there when one of them applies.
                bool applies = false;
                for (const doc::FieldInfo* g : doc::fieldsOf(kind))
                    applies |= QLatin1String(g->key) == QLatin1String(f->key)
                            && doc::fieldApplies(m_doc->scene(), kind, id, *g);
                QVERIFY2(shown == applies, qPrintable(QStringLiteral("%1 of %2: shown %3, applies %4")
                                                          .arg(name, doc::itemPath(m_doc->scene(), kind, id))
                                                          .arg(shown).arg(applies)));
                rows += shown;
            }
            // Nothing is shown as raw JSON: every row is a described field.
            for (QWidget* w : m_inspector->findChildren<QWidget*>())
                if (w->objectName().startsWith(QStringLiteral("field:")) && w->isVisibleTo(m_inspector.get()))
                    QVERIFY(doc::findField(kind, w->objectName().mid(6)));
        }
        QVERIFY(rows > 200);
        // An attribute keyframe shows no hold and no plausibility, a position keyframe does.
        show(doc::ItemKind::Keyframe, keyframeOf(m_doc->scene(), sim::KeyframeKind::Attribute));
        QVERIFY(!m_inspector->findChild<QWidget*>(QStringLiteral("field:hold.stiffness")));
        QVERIFY(!m_inspector->findChild<QWidget*>(QStringLiteral("field:plausibility.enabled")));
    }

    void unitsAreUtf8AndNumbersPlain()
    {
        const std::uint32_t k = m_doc->scene().keyframes.front().id;
        show(doc::ItemKind::Keyframe, k);
        auto* box = m_inspector->findChild<QWidget*>(QStringLiteral("field:hold.stiffness"))->findChild<QDoubleSpinBox*>();
        QCOMPARE(box->suffix(), QStringLiteral(" 1/s\u00b2"));
        auto* arrival = m_inspector->findChild<QWidget*>(QStringLiteral("field:arrival"))->findChild<QDoubleSpinBox*>();
        QCOMPARE(arrival->text(), QStringLiteral("%1 frames").arg(m_doc->scene().findKeyframe(k)->arrival));
    }

    void numberBoxEditsWithKeys()
    {
        const std::uint32_t k = m_doc->scene().keyframes.front().id;
        show(doc::ItemKind::Keyframe, k);
        auto* box = m_inspector->findChild<QWidget*>(QStringLiteral("field:hold.stiffness"))->findChild<QDoubleSpinBox*>();
        const double before = m_doc->scene().findKeyframe(k)->hold.stiffness;
        QCOMPARE(box->value(), before);
        const int steps = m_doc->undoStack()->count();
        box->setFocus();
        box->selectAll();
        QTest::keyClicks(box, QStringLiteral("150"));
        QTest::keyClick(box, Qt::Key_Return);
        QCOMPARE(m_doc->scene().findKeyframe(k)->hold.stiffness, 150.0);
        QCOMPARE(m_doc->undoStack()->count(), steps + 1);
        m_doc->undoStack()->undo();
        QCOMPARE(m_doc->scene().findKeyframe(k)->hold.stiffness, before);
        QCOMPARE(box->value(), before); // the row follows undo
    }

    void checkBoxReachesArriveAtRest()
    {
        const std::uint32_t k = m_doc->scene().keyframes.front().id;
        show(doc::ItemKind::Keyframe, k);
        auto* box = m_inspector->findChild<QWidget*>(QStringLiteral("field:arriveAtRest"))->findChild<QCheckBox*>();
        QVERIFY(box);
        QVERIFY(!m_doc->scene().findKeyframe(k)->arriveAtRest);
        QTest::mouseClick(box, Qt::LeftButton, {}, QPoint(8, box->height() / 2));
        QVERIFY(m_doc->scene().findKeyframe(k)->arriveAtRest);
        m_doc->undoStack()->undo();
        QVERIFY(!m_doc->scene().findKeyframe(k)->arriveAtRest);
    }

    void comboPicksEnumAndShape()
    {
        const std::uint32_t k = m_doc->scene().keyframes.front().id;
        show(doc::ItemKind::Keyframe, k);
        auto* fill = m_inspector->findChild<QWidget*>(QStringLiteral("field:target.sampling"))->findChild<QComboBox*>();
        QCOMPARE(fill->currentText(), QStringLiteral("Blue noise"));
        fill->setFocus();
        QTest::keyClick(fill, Qt::Key_Up);
        QCOMPARE(m_doc->scene().findKeyframe(k)->target.sampling, geometry::SamplingMethod::UniformRandom);
        auto* morph = m_inspector->findChild<QWidget*>(QStringLiteral("field:target.morphFrom"))->findChild<QComboBox*>();
        QCOMPARE(morph->currentIndex(), 0); // "none"
        morph->setFocus();
        QTest::keyClick(morph, Qt::Key_Down);
        QCOMPARE(m_doc->scene().findKeyframe(k)->target.morphFrom, std::optional(m_doc->scene().shapes.front().id));
    }

    void colourButtonOpensTheDialogAndKeepsTheAlpha()
    {
        // The dialog picks the colour; the alpha is the row's own box, so the dialog shows none and
        // its HTML field reads #RRGGBB.
        const std::uint32_t k = keyframeOf(m_doc->scene(), sim::KeyframeKind::Attribute);
        show(doc::ItemKind::Keyframe, k);
        const double alpha = (*m_doc->scene().findKeyframe(k)->attributes.color)[3];
        auto* button = m_inspector->findChild<QWidget*>(QStringLiteral("field:attributes.color"))->findChild<QPushButton*>();
        QVERIFY(button);
        bool sawAlpha = true;
        QString html;
        QTimer::singleShot(0, this, [&] {
            auto* dialog = qobject_cast<QColorDialog*>(QApplication::activeModalWidget());
            QVERIFY(dialog);
            sawAlpha = dialog->testOption(QColorDialog::ShowAlphaChannel);
            for (QLineEdit* e : dialog->findChildren<QLineEdit*>())
                if (e->text().startsWith(QLatin1Char('#')))
                    html = e->text();
            dialog->setCurrentColor(QColor(255, 0, 0));
            QTest::keyClick(dialog, Qt::Key_Return);
        });
        QTest::mouseClick(button, Qt::LeftButton);
        QVERIFY(!sawAlpha);
        QCOMPARE(html.size(), 7);
        const auto& c = m_doc->scene().findKeyframe(k)->attributes.color;
        QVERIFY(c.has_value());
        QCOMPARE((*c)[0], 1.0);
        QCOMPARE((*c)[1], 0.0);
        QCOMPARE((*c)[3], alpha);
    }

    void colourIsTypedAsHexWithTheAlphaApart()
    {
        const std::uint32_t k = keyframeOf(m_doc->scene(), sim::KeyframeKind::Attribute);
        show(doc::ItemKind::Keyframe, k);
        QWidget* row = m_inspector->findChild<QWidget*>(QStringLiteral("field:attributes.color"));
        auto* hex = row->findChild<QLineEdit*>(QStringLiteral("colorHex"));
        auto* alpha = row->findChild<QDoubleSpinBox*>(QStringLiteral("colorAlpha"));
        QVERIFY(hex && alpha);
        const auto color = [&] { return *m_doc->scene().findKeyframe(k)->attributes.color; };
        // Shown as the sRGB hex of the document's linear colour, and the alpha in percent.
        const sim::Vec4 before = color();
        const auto srgb = [](double v) { return render::linearToSrgb8(static_cast<float>(v)); };
        QCOMPARE(hex->text(), QColor(srgb(before[0]), srgb(before[1]), srgb(before[2])).name().toUpper());
        QCOMPARE(alpha->value(), std::round(before[3] * 1000.0) / 10.0);
        QCOMPARE(alpha->suffix(), QStringLiteral(" %"));
        const int steps = m_doc->undoStack()->count();

        // Typed hex: the colour changes, the alpha stays exactly.
        hex->setFocus();
        hex->selectAll();
        QTest::keyClicks(hex, QStringLiteral("#FF8000"));
        QTest::keyClick(hex, Qt::Key_Return);
        QCOMPARE(m_doc->undoStack()->count(), steps + 1);
        QCOMPARE(color()[0], 1.0);
        QVERIFY(std::abs(color()[1] - render::srgb8ToLinear(128)) < 1e-7);
        QCOMPARE(color()[2], 0.0);
        QCOMPARE(color()[3], before[3]);
        QCOMPARE(hex->text(), QStringLiteral("#FF8000"));

        // Without the '#' too; a half-typed colour snaps back and changes nothing.
        hex->selectAll();
        QTest::keyClicks(hex, QStringLiteral("00ff00"));
        QTest::keyClick(hex, Qt::Key_Return);
        QCOMPARE(color()[1], 1.0);
        QCOMPARE(color()[0], 0.0);
        const int typed = m_doc->undoStack()->count();
        hex->selectAll();
        QTest::keyClicks(hex, QStringLiteral("#12"));
        QTest::keyClick(hex, Qt::Key_Return);
        QCOMPARE(m_doc->undoStack()->count(), typed);
        QCOMPARE(hex->text(), QStringLiteral("#00FF00"));

        // The alpha typed in percent: 50 % is 0.5 exactly, the colour stays.
        const sim::Vec4 rgb = color();
        alpha->setFocus();
        alpha->selectAll();
        QTest::keyClicks(alpha, QStringLiteral("50"));
        QTest::keyClick(alpha, Qt::Key_Return);
        QCOMPARE(color()[3], 0.5);
        QCOMPARE(color()[0], rgb[0]);
        QCOMPARE(color()[1], rgb[1]);
        QCOMPARE(color()[2], rgb[2]);
        QCOMPARE(m_doc->undoStack()->count(), typed + 1);
        m_doc->undoStack()->undo();
        QCOMPARE(color()[3], before[3]);
    }

    void tooltipsAreTheFieldsHelp()
    {
        // Every row and its label say what the value does (the field's help), never the label again.
        int rows = 0;
        for (const auto& [kind, id] : everyItem(m_doc->scene())) {
            show(kind, id);
            unfoldAll();
            auto* form = qobject_cast<QFormLayout*>(m_inspector->findChild<QScrollArea*>()->widget()->layout());
            QVERIFY(form);
            for (const doc::FieldInfo* f : doc::fieldsOf(kind)) {
                QWidget* row = m_inspector->findChild<QWidget*>(QStringLiteral("field:") + QLatin1String(f->key));
                if (!row || !row->isVisibleTo(m_inspector.get()) || f->type == doc::FieldType::Custom
                    || !doc::fieldApplies(m_doc->scene(), kind, id, *f))
                    continue;
                const QString help = QString::fromUtf8(f->help);
                QVERIFY2(row->toolTip().startsWith(help), qPrintable(QLatin1String(f->key) + QStringLiteral(": ") + row->toolTip()));
                QVERIFY(row->toolTip() != QString::fromUtf8(f->label));
                if (QWidget* label = form->labelForField(row))
                    QCOMPARE(label->toolTip(), row->toolTip());
                ++rows;
            }
        }
        QVERIFY(rows > 150);
        // Numbers say their range too.
        show(doc::ItemKind::Keyframe, m_doc->scene().keyframes.front().id);
        QVERIFY(m_inspector->findChild<QWidget*>(QStringLiteral("field:hold.stiffness"))->toolTip().endsWith(
            QStringLiteral("Range: [1e-06, 1000000] 1/s\u00b2")));
    }

    void advancedAndDiagnosticsStartFolded()
    {
        const std::uint32_t k = m_doc->scene().keyframes.front().id; // a position keyframe
        show(doc::ItemKind::Keyframe, k);
        const auto heading = [&](const QString& name) {
            return m_inspector->findChild<QToolButton*>(QStringLiteral("section:") + name);
        };
        const auto shown = [&](const char* key) {
            QWidget* row = m_inspector->findChild<QWidget*>(QStringLiteral("field:") + QLatin1String(key));
            return row && row->isVisibleTo(m_inspector.get());
        };
        // The paper's parameters are folded away under "Advanced", after the artist's fields.
        QToolButton* advanced = heading(QStringLiteral("Advanced"));
        QVERIFY(advanced && advanced->isVisibleTo(m_inspector.get()) && !advanced->isChecked());
        QVERIFY(m_inspector->findChild<QWidget*>(QStringLiteral("field:rMin")));
        QVERIFY(!shown("rMin"));
        QVERIFY(!shown("plausibility.sigmaD"));
        QVERIFY(shown("arriveAtRest"));
        QVERIFY(shown("plausibility.enabled"));
        QVERIFY(heading(QStringLiteral("Hold and release"))->isChecked());
        QTest::mouseClick(advanced, Qt::LeftButton);
        QVERIFY(shown("rMin") && shown("plausibility.sigmaD"));
        // The diagnostics block is folded too; a click opens it.
        QToolButton* diagnostics = heading(QStringLiteral("Diagnostics"));
        QVERIFY(diagnostics && diagnostics->isVisibleTo(m_inspector.get()) && !diagnostics->isChecked());
        auto* figures = m_inspector->findChild<QLabel*>(QStringLiteral("keyframeDiagnostics"));
        QVERIFY(!figures->isVisibleTo(m_inspector.get()));
        QVERIFY(m_inspector->diagnosticsText().contains(QStringLiteral("playhead")));
        QTest::mouseClick(diagnostics, Qt::LeftButton);
        QVERIFY(figures->isVisibleTo(m_inspector.get()));
        // An edit of the same item keeps what is open; another item starts folded again.
        QVERIFY(m_inspector->edit(QStringLiteral("plausibility.enabled"), true));
        QApplication::processEvents();
        QVERIFY(heading(QStringLiteral("Advanced"))->isChecked() && shown("rMin"));
        QTest::mouseClick(heading(QStringLiteral("Hold and release")), Qt::LeftButton);
        QVERIFY(!shown("hold.stiffness"));
        show(doc::ItemKind::Settings, 0);
        show(doc::ItemKind::Keyframe, k);
        QVERIFY(!heading(QStringLiteral("Advanced"))->isChecked() && !shown("rMin"));
        QVERIFY(shown("hold.stiffness"));
        QVERIFY(!heading(QStringLiteral("Diagnostics"))->isChecked() && !figures->isVisibleTo(m_inspector.get()));
    }

    void vectorRowEditsOneComponent()
    {
        const std::uint32_t src = m_doc->scene().sources.front().def.id;
        show(doc::ItemKind::Source, src);
        auto* y = m_inspector->findChild<QWidget*>(QStringLiteral("field:center"))->findChild<QDoubleSpinBox*>(QStringLiteral("y"));
        QVERIFY(y);
        const sim::Vec3 before = m_doc->scene().findSource(src)->def.center;
        y->setFocus();
        y->selectAll();
        QTest::keyClicks(y, QStringLiteral("0.5"));
        QTest::keyClick(y, Qt::Key_Return);
        const sim::Vec3 after = m_doc->scene().findSource(src)->def.center;
        QCOMPARE(after.y(), 0.5);
        QCOMPARE(after.x(), before.x());
        QCOMPARE(after.z(), before.z());
    }

    void textAndCurveRows()
    {
        const std::uint32_t k = keyframeOf(m_doc->scene(), sim::KeyframeKind::Position, true);
        show(doc::ItemKind::Keyframe, k);
        auto* curve = m_inspector->findChild<QWidget*>(QStringLiteral("field:weight.curve"))->findChild<QLineEdit*>();
        curve->setFocus();
        curve->selectAll();
        QTest::keyClicks(curve, QStringLiteral("1, 0.2, 0"));
        QTest::keyClick(curve, Qt::Key_Return);
        QCOMPARE(m_doc->scene().findKeyframe(k)->weight.curve, (std::vector<double>{1.0, 0.2, 0.0}));
        auto* name = m_inspector->findChild<QWidget*>(QStringLiteral("field:name"))->findChild<QLineEdit*>();
        name->setFocus();
        name->selectAll();
        QTest::keyClicks(name, QStringLiteral("formed"));
        QTest::keyClick(name, Qt::Key_Return);
        QCOMPARE(m_doc->scene().findKeyframe(k)->name, QStringLiteral("formed").toStdString());
        // A refused curve sample (above 1) names the keyframe and the field in words.
        curve->setFocus();
        curve->selectAll();
        QTest::keyClicks(curve, QStringLiteral("2, 0"));
        QTest::keyClick(curve, Qt::Key_Return);
        QVERIFY2(m_inspector->lastError().startsWith(QStringLiteral("Keyframe \u201cformed\u201d: Weight curve must be in [0, 1]")),
                 qPrintable(m_inspector->lastError()));
        QCOMPARE(m_doc->scene().findKeyframe(k)->weight.curve, (std::vector<double>{1.0, 0.2, 0.0}));
    }

    void optionalFieldIsSetByItsBox()
    {
        const std::uint32_t k = keyframeOf(m_doc->scene(), sim::KeyframeKind::Attribute);
        show(doc::ItemKind::Keyframe, k);
        auto* row = m_inspector->findChild<QWidget*>(QStringLiteral("field:attributes.opacity"));
        auto* set = row->findChild<QCheckBox*>(QStringLiteral("set"));
        QVERIFY(!m_doc->scene().findKeyframe(k)->attributes.opacity);
        QTest::mouseClick(set, Qt::LeftButton, {}, QPoint(8, set->height() / 2));
        QVERIFY(m_doc->scene().findKeyframe(k)->attributes.opacity.has_value());
        QTest::mouseClick(set, Qt::LeftButton, {}, QPoint(8, set->height() / 2));
        QVERIFY(!m_doc->scene().findKeyframe(k)->attributes.opacity);
    }

    void wheelNeedsFocusAndEditsKeepTheScroll()
    {
        const std::uint32_t k = m_doc->scene().keyframes.front().id;
        show(doc::ItemKind::Keyframe, k);
        auto* scroll = m_inspector->findChild<QScrollArea*>();
        QScrollBar* bar = scroll->verticalScrollBar();
        QVERIFY(bar->maximum() > 0);
        unfoldAll(); // the candidates are under "Advanced"
        QApplication::processEvents();
        bar->setValue(bar->maximum());
        auto* box = m_inspector->findChild<QWidget*>(QStringLiteral("field:plausibility.maxAttempts"))->findChild<QDoubleSpinBox*>();
        const double attempts = box->value();
        // The wheel over a spin box without focus scrolls the form, it does not change the value.
        m_inspector->setFocus();
        const QPoint at = box->rect().center();
        QWheelEvent wheel(at, box->mapToGlobal(at), QPoint(), QPoint(0, 120), Qt::NoButton, Qt::NoModifier,
                          Qt::NoScrollPhase, false);
        QApplication::sendEvent(box, &wheel);
        QCOMPARE(box->value(), attempts);
        QCOMPARE(m_doc->scene().findKeyframe(k)->plausibility.maxAttempts, static_cast<int>(attempts));
        const int scrolled = bar->value();
        QVERIFY(m_inspector->edit(QStringLiteral("plausibility.enabled"), true));
        QCOMPARE(bar->value(), scrolled);
        QCOMPARE(scroll->horizontalScrollBar()->maximum(), 0);
    }

    void densityVolumesAreEditedAsRows()
    {
        // The coverage scene's first density keyframe: a box, a sphere and a mesh shape's volume.
        std::uint32_t k = 0;
        for (const auto& x : m_doc->scene().keyframes)
            if (x.kind == sim::KeyframeKind::Density && k == 0)
                k = x.id;
        show(doc::ItemKind::Keyframe, k);
        const auto areas = [&] { return m_doc->scene().findKeyframe(k)->density.areas; };
        const auto row = [&](const QString& name) { return m_inspector->findChild<QWidget*>(name); };
        // Each area shows the fields of its kind only.
        QVERIFY(row(QStringLiteral("densityArea:0:halfExtents")) && !row(QStringLiteral("densityArea:0:shape")));
        QVERIFY(!row(QStringLiteral("densityArea:0:radius")) && row(QStringLiteral("densityArea:0:center")));
        QVERIFY(row(QStringLiteral("densityArea:1:radius")) && !row(QStringLiteral("densityArea:1:halfExtents")));
        QVERIFY(row(QStringLiteral("densityArea:2:shape")) && row(QStringLiteral("densityArea:2:z")));
        QVERIFY(!row(QStringLiteral("densityArea:2:center")));
        const int steps = m_doc->undoStack()->count();

        // The sphere's radius typed in: one undo step.
        auto* radius = row(QStringLiteral("densityArea:1:radius"))->findChild<QDoubleSpinBox*>();
        QVERIFY(radius);
        radius->setFocus();
        radius->selectAll();
        QTest::keyClicks(radius, QStringLiteral("0.3"));
        QTest::keyClick(radius, Qt::Key_Return);
        QCOMPARE(areas()[1].radius, 0.3);
        QCOMPARE(m_doc->undoStack()->count(), steps + 1);

        // Add box and Add sphere append solids in the middle of the view, shares split evenly.
        QTest::mouseClick(m_inspector->findChild<QPushButton*>(QStringLiteral("addDensityBox")), Qt::LeftButton);
        QApplication::processEvents();
        QTest::mouseClick(m_inspector->findChild<QPushButton*>(QStringLiteral("addDensitySphere")), Qt::LeftButton);
        QApplication::processEvents();
        QCOMPARE(areas().size(), std::size_t{5});
        QCOMPARE(areas()[3].kind, doc::AreaKind::Box);
        QCOMPARE(areas()[4].kind, doc::AreaKind::Sphere);
        QCOMPARE(areas()[4].fraction, 0.2);
        const auto& st = m_doc->scene().settings;
        QCOMPARE(areas()[3].center, sim::Vec3(st.viewCenterX, st.viewCenterY, 0.0));
        QVERIFY(row(QStringLiteral("densityArea:4:radius")));
        QVERIFY(row(QStringLiteral("densityArea:3:halfExtents")));

        // Undone step by step back to the file's areas, rows following.
        while (m_doc->undoStack()->index() > steps)
            m_doc->undoStack()->undo();
        QApplication::processEvents();
        QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete); // the old rows
        QCOMPARE(areas(), testing::fieldCoverageScene().findKeyframe(k)->density.areas);
        QVERIFY(!row(QStringLiteral("densityArea:3:halfExtents")));
        QVERIFY(row(QStringLiteral("densityArea:1:radius")));
    }

    void densityAreasAreEditedAsRows()
    {
        const std::uint32_t k = keyframeOf(m_doc->scene(), sim::KeyframeKind::Density);
        show(doc::ItemKind::Keyframe, k);
        const auto areas = [&] { return m_doc->scene().findKeyframe(k)->density.areas; };
        QCOMPARE(areas().size(), std::size_t{2});
        QVERIFY(m_inspector->findChild<QWidget*>(QStringLiteral("field:density.areas")));
        const int steps = m_doc->undoStack()->count();

        // A share typed into the second area's box.
        auto* share = m_inspector->findChild<QWidget*>(QStringLiteral("densityArea:1:fraction"))->findChild<QDoubleSpinBox*>();
        QVERIFY(share);
        share->setFocus();
        share->selectAll();
        QTest::keyClicks(share, QStringLiteral("0.25"));
        QTest::keyClick(share, Qt::Key_Return);
        QCOMPARE(areas()[1].fraction, 0.25);
        QCOMPARE(m_doc->undoStack()->count(), steps + 1);

        // The first area moved to the other shape with its picker.
        auto* shape = m_inspector->findChild<QWidget*>(QStringLiteral("densityArea:0:shape"))->findChild<QComboBox*>();
        QVERIFY(shape);
        const std::uint32_t before = areas()[0].shape;
        shape->setFocus();
        QTest::keyClick(shape, shape->currentIndex() == 0 ? Qt::Key_Down : Qt::Key_Up);
        QVERIFY(areas()[0].shape != before);

        // Adding an area splits the shares evenly; removing one drops its row.
        auto* add = m_inspector->findChild<QPushButton*>(QStringLiteral("addDensityArea"));
        QTest::mouseClick(add, Qt::LeftButton);
        QApplication::processEvents();
        QCOMPARE(areas().size(), std::size_t{3});
        QCOMPARE(areas()[2].fraction, 1.0 / 3.0);
        QVERIFY(m_inspector->findChild<QWidget*>(QStringLiteral("densityArea:2:fraction")));
        QTest::mouseClick(m_inspector->findChild<QPushButton*>(QStringLiteral("removeDensityArea:0")), Qt::LeftButton);
        QApplication::processEvents();
        QCOMPARE(areas().size(), std::size_t{2});
        QTest::mouseClick(m_inspector->findChild<QPushButton*>(QStringLiteral("removeDensityArea:0")), Qt::LeftButton);
        QApplication::processEvents();
        QCOMPARE(areas().size(), std::size_t{1});

        // The last area cannot go: refused in words, the document unchanged.
        const int kept = m_doc->undoStack()->count();
        QTest::mouseClick(m_inspector->findChild<QPushButton*>(QStringLiteral("removeDensityArea:0")), Qt::LeftButton);
        QApplication::processEvents();
        QCOMPARE(areas().size(), std::size_t{1});
        QCOMPARE(m_doc->undoStack()->count(), kept);
        QVERIFY2(!m_inspector->lastError().isEmpty(), "no message for the refused removal");

        // Every step undoes back to the file's two areas.
        while (m_doc->undoStack()->index() > steps)
            m_doc->undoStack()->undo();
        QApplication::processEvents();
        QCOMPARE(areas(), testing::fieldCoverageScene().findKeyframe(k)->density.areas);
        QVERIFY(m_inspector->findChild<QWidget*>(QStringLiteral("densityArea:1:fraction")));
    }

private:
    /// Shows an item and lets the new rows be shown (a layout shows the widgets it gets later).
    void show(doc::ItemKind kind, std::uint32_t id)
    {
        m_inspector->showItem(kind, id);
        QApplication::processEvents();
    }

    /// Opens every folded section heading with a click.
    void unfoldAll()
    {
        for (QToolButton* heading : m_inspector->sectionHeadings())
            if (!heading->isChecked())
                QTest::mouseClick(heading, Qt::LeftButton);
        QApplication::processEvents();
    }

    std::unique_ptr<doc::Document> m_doc;
    std::unique_ptr<ui::Inspector> m_inspector;
};

QTEST_MAIN(TestInspector)
#include "test_inspector.moc"
