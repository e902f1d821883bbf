// Issue 24: the volumetric look's lights in the inspector (the scene settings): Add Light, an
// edited intensity, a kind switched to point, Remove; each one undo step that Ctrl+Z-style undo
// takes back, and a refused value leaves the document as it was.
#include "document/document.h"
#include "inspector.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QPushButton>
#include <QUndoStack>
#include <QtTest>

using namespace ks;

class TestLightsEditor : public QObject
{
    Q_OBJECT

private:
    std::unique_ptr<doc::Document> m_doc;
    std::unique_ptr<ui::Inspector> m_inspector;

    template <typename W>
    W* find(const QString& name)
    {
        QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete); // rows a change replaced
        return m_inspector->findChild<W*>(name);
    }

private slots:
    void init()
    {
        doc::Scene scene;
        scene.settings.shading = render::Shading::Volumetric;
        m_doc = std::make_unique<doc::Document>(scene);
        m_inspector = std::make_unique<ui::Inspector>(m_doc.get());
        m_inspector->resize(420, 900);
        m_inspector->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_inspector.get()));
        m_inspector->showItem(doc::ItemKind::Settings, 0);
    }

    void cleanup()
    {
        m_inspector.reset();
        m_doc.reset();
    }

    void addEditSwitchRemoveAndUndo()
    {
        QUndoStack* undo = m_doc->undoStack();
        auto* add = find<QPushButton>(QStringLiteral("addLight"));
        QVERIFY(add);
        QTest::mouseClick(add, Qt::LeftButton);
        QCOMPARE(m_doc->scene().settings.lights.size(), std::size_t(1));
        QCOMPARE(undo->count(), 1);

        auto* intensity = find<QDoubleSpinBox>(QStringLiteral("lightIntensity:0"));
        QVERIFY(intensity);
        intensity->setValue(3.25);
        QCOMPARE(m_doc->scene().settings.lights[0].intensity, 3.25);
        QCOMPARE(undo->count(), 2);

        auto* kind = find<QComboBox>(QStringLiteral("lightKind:0"));
        QVERIFY(kind);
        kind->setCurrentIndex(1);
        emit kind->activated(1);
        QCOMPARE(m_doc->scene().settings.lights[0].kind, render::LightKind::Point);
        QVERIFY(find<QDoubleSpinBox>(QStringLiteral("lightVector:0:2")));
        QCOMPARE(find<QDoubleSpinBox>(QStringLiteral("lightVector:0:2"))->value(),
                 m_doc->scene().settings.lights[0].position.z());

        undo->undo(); // back to directional
        QCOMPARE(m_doc->scene().settings.lights[0].kind, render::LightKind::Directional);
        undo->undo(); // the intensity
        QCOMPARE(m_doc->scene().settings.lights[0].intensity, 1.5);
        QCOMPARE(find<QDoubleSpinBox>(QStringLiteral("lightIntensity:0"))->value(), 1.5); // the row follows
        undo->redo();
        QCOMPARE(m_doc->scene().settings.lights[0].intensity, 3.25);

        auto* remove = find<QPushButton>(QStringLiteral("removeLight:0"));
        QVERIFY(remove);
        QTest::mouseClick(remove, Qt::LeftButton);
        QVERIFY(m_doc->scene().settings.lights.empty());
        undo->undo();
        QCOMPARE(m_doc->scene().settings.lights.size(), std::size_t(1));
    }

    void theListStopsAtTheLimit()
    {
        auto* add = find<QPushButton>(QStringLiteral("addLight"));
        QVERIFY(add);
        for (int i = 0; i < render::kMaxLights; ++i)
            QTest::mouseClick(find<QPushButton>(QStringLiteral("addLight")), Qt::LeftButton);
        QCOMPARE(m_doc->scene().settings.lights.size(), std::size_t(render::kMaxLights));
        const int steps = m_doc->undoStack()->count();
        QTest::mouseClick(find<QPushButton>(QStringLiteral("addLight")), Qt::LeftButton); // refused
        QCOMPARE(m_doc->scene().settings.lights.size(), std::size_t(render::kMaxLights));
        QCOMPARE(m_doc->undoStack()->count(), steps);
    }
};

QTEST_MAIN(TestLightsEditor)
#include "test_lights_editor.moc"
