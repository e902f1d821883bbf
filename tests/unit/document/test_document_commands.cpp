// The editor side: every command family changes the model through Document, emits one typed
// ChangeEvent, and undo/redo restore the model exactly; drags merge into one undo step.

#include "document/commands/item_commands.h"
#include "document/commands/keyframe_commands.h"
#include "document/commands/rename_command.h"
#include "document/commands/set_field_command.h"
#include "document/commands/shape_commands.h"
#include "document/document.h"
#include "document/document_error.h"
#include "document/examples.h"
#include "document/fields/force_fields.h"
#include "document/fields/keyframe_fields.h"
#include "document/fields/settings_fields.h"
#include "document/item_json.h"
#include "document/scene_writer.h"

#include <cmath>
#include <memory>
#include <QJsonArray>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

using namespace ks;
using namespace ks::doc;

namespace {

Shape square(std::uint32_t id)
{
    Shape s;
    s.id = id;
    s.name = "square";
    s.origin = ShapeOrigin::Drawn;
    geometry::PolygonWithHoles p;
    p.outer.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    s.paths = geometry::pathsFrom(geometry::Shape{{p}});
    return s;
}

/// Pushes `command`, checks the model changed, then undo gives `before` back and redo `after`.
void checkUndoRedo(Document& doc, QUndoCommand* command)
{
    const Scene before = doc.scene();
    doc.undoStack()->push(command);
    const Scene after = doc.scene();
    QVERIFY(!(after == before));
    doc.undoStack()->undo();
    QVERIFY(doc.scene() == before);
    QCOMPARE(SceneWriter::write(doc.scene()), SceneWriter::write(before));
    doc.undoStack()->redo();
    QVERIFY(doc.scene() == after);
}

} // namespace

class TestDocumentCommands : public QObject
{
    Q_OBJECT

private slots:
    void addAndRemoveEveryKind()
    {
        Document doc(exampleScene("howdy"));
        const std::uint32_t id = doc.scene().nextId();
        checkUndoRedo(doc, new AddShape(&doc, square(id)));
        Keyframe k;
        k.id = id + 1;
        k.activation = 10;
        k.arrival = 20;
        k.target.shape = id;
        checkUndoRedo(doc, new AddKeyframe(&doc, k));
        Source s;
        s.def.id = id + 2;
        checkUndoRedo(doc, new AddSource(&doc, s));
        Force f;
        f.def.id = id + 3;
        f.def.kind = sim::ForceKind::Wind;
        checkUndoRedo(doc, new AddForce(&doc, f));
        checkUndoRedo(doc, new RemoveItem(&doc, ItemKind::Force, 2));
        checkUndoRedo(doc, new RemoveItem(&doc, ItemKind::Keyframe, 6));
        checkUndoRedo(doc, new RemoveItem(&doc, ItemKind::Source, 1));
        // Undo everything: the example again, exactly.
        while (doc.undoStack()->canUndo())
            doc.undoStack()->undo();
        QVERIFY(doc.scene() == exampleScene("howdy"));
        QVERIFY_THROWS_EXCEPTION(DocumentError, RemoveItem(&doc, ItemKind::Shape, 999));
        QVERIFY_THROWS_EXCEPTION(DocumentError, doc.insertItem(square(5), -1));
    }

    void removeKeepsTheIndex()
    {
        Document doc(exampleScene("image-morph"));
        doc.undoStack()->push(new RemoveItem(&doc, ItemKind::Keyframe, 21));
        QCOMPARE(doc.scene().keyframes.size(), std::size_t(2));
        doc.undoStack()->undo();
        QCOMPARE(doc.scene().keyframes[1].id, 21u);
    }

    void moveItemReordersWithOneChange()
    {
        Document doc(exampleScene("image-morph"));
        const std::vector<Keyframe> before = doc.scene().keyframes;
        QVERIFY(before.size() >= 2);
        QSignalSpy spy(&doc, &Document::changed);
        checkUndoRedo(doc, new MoveItem(&doc, ItemKind::Keyframe, before[0].id, 1));
        QCOMPARE(doc.scene().keyframes[1], before[0]);
        QCOMPARE(doc.scene().keyframes[0], before[1]);
        QCOMPARE(spy.size(), 3); // push, undo, redo: one change each
        const auto e = spy.first().first().value<ChangeEvent>();
        QCOMPARE(e.action, ChangeAction::Modified);
        QCOMPARE(e.id, before[0].id);
        QCOMPARE(e.firstFrame, static_cast<std::int64_t>(before[0].activation));
        QVERIFY_THROWS_EXCEPTION(DocumentError, MoveItem(&doc, ItemKind::Source, 999, 0));
    }

    void anItemRoundTripsThroughItsJson()
    {
        const Scene scene = exampleScene("image-morph");
        for (const Item& item : {Item(scene.sources[0]), Item(scene.shapes[0]), Item(scene.keyframes[0])})
            QVERIFY(readItemJson(writeItemJson(item), scene.settings) == item);
        QVERIFY_THROWS_EXCEPTION(DocumentError, readItemJson("{\"sources\": [1]}", scene.settings));
        QVERIFY_THROWS_EXCEPTION(DocumentError, readItemJson("not json", scene.settings));
    }

    void moveVertexMergesADrag()
    {
        Document doc(exampleScene("howdy"));
        const std::uint32_t id = doc.scene().nextId();
        doc.undoStack()->push(new AddShape(&doc, square(id)));
        const Scene before = doc.scene();
        for (int i = 1; i <= 10; ++i)
            doc.undoStack()->push(new MoveNode(&doc, id, 0, 2, {1.0 + 0.1 * i, 1.0}));
        QCOMPARE(doc.undoStack()->count(), 2);
        QCOMPARE(doc.scene().findShape(id)->paths.paths[0].nodes[2].p, geometry::Point(2.0, 1.0));
        doc.undoStack()->undo();
        QVERIFY(doc.scene() == before);
        checkUndoRedo(doc, new MoveNode(&doc, id, 0, 0, {-1.0, -1.0}));
        QVERIFY_THROWS_EXCEPTION(DocumentError, MoveNode(&doc, id, 0, 9, {0, 0}));
        QVERIFY_THROWS_EXCEPTION(DocumentError, MoveNode(&doc, 5, 0, 0, {0, 0})); // text shape
        QVERIFY_THROWS_EXCEPTION(DocumentError, MoveNode(&doc, id, 0, 0, {1e308, 0}));
    }

    void setValueEditsAndValidates()
    {
        Document doc(exampleScene("howdy"));
        checkUndoRedo(doc, SetField::fromJson(&doc, ItemKind::Keyframe, 6, "hold.durationFrames", 30));
        QCOMPARE(doc.scene().findKeyframe(6)->hold.durationFrames, 30.0);
        checkUndoRedo(doc, SetField::fromJson(&doc, ItemKind::Force, 2, "strength", 2.5));
        const QJsonArray red{1, 0, 0, 1};
        checkUndoRedo(doc, SetField::fromJson(&doc, ItemKind::Source, 1, "color", red));
        checkUndoRedo(doc, SetField::fromJson(&doc, ItemKind::Shape, 5, "text.text", "Hello"));
        checkUndoRedo(doc, SetField::fromJson(&doc, ItemKind::Settings, 0, "seed", 99));
        checkUndoRedo(doc, SetField::fromJson(&doc, ItemKind::ExportSettings, 0, "ply", true));
        checkUndoRedo(doc, SetField::fromJson(&doc, ItemKind::Keyframe, 6, "rMin", 0.0));
        QCOMPARE(doc.scene().findKeyframe(6)->rMin, 0.0);

        const Scene before = doc.scene();
        try {
            std::unique_ptr<SetField> bad(SetField::fromJson(&doc, ItemKind::Keyframe, 6, "arrival", 10));
            QFAIL("accepted an arrival before activation");
        } catch (const DocumentError& e) {
            QCOMPARE(QString::fromStdString(e.what()), QStringLiteral("keyframes[0].arrival: must be after activation"));
        }
        QVERIFY_THROWS_EXCEPTION(DocumentError, delete SetField::fromJson(&doc, ItemKind::Keyframe, 6, "id", 7));
        QVERIFY_THROWS_EXCEPTION(DocumentError, delete SetField::fromJson(&doc, ItemKind::Settings, 0, "fps", 0));
        QVERIFY_THROWS_EXCEPTION(DocumentError, delete SetField::fromJson(&doc, ItemKind::Force, 2, "kind", "gravty"));
        QVERIFY(doc.scene() == before);
    }

    void wholeNumbersReachEveryNumericField()
    {
        // The timeline and the canvas hand whole frames as integers; the field's own kind decides
        // how they are stored (one conversion, in SetField), so an int never fails a Frames field.
        Document doc(exampleScene("howdy"));
        const std::int64_t frame = 150;
        checkUndoRedo(doc, new SetField(&doc, ItemKind::Keyframe, 6, keyframe_fields::arrival.info, frame));
        QCOMPARE(doc.scene().findKeyframe(6)->arrival, 150.0);
        checkUndoRedo(doc, new SetField(&doc, ItemKind::Keyframe, 6, keyframe_fields::holdDuration.info, 45));
        QCOMPARE(doc.scene().findKeyframe(6)->hold.durationFrames, 45.0);
        checkUndoRedo(doc, new SetField(&doc, ItemKind::Force, 2, force_fields::startFrame.info, 10));
        QCOMPARE(doc.scene().findForce(2)->startFrame, 10.0);
        // A whole double reaches an integer field; a fractional one is refused in words.
        checkUndoRedo(doc, new SetField(&doc, ItemKind::Settings, 0, settings_fields::durationFrames.info, 300.0));
        QCOMPARE(doc.scene().settings.durationFrames, 300);
        try {
            SetField bad(&doc, ItemKind::Settings, 0, settings_fields::durationFrames.info, 300.5);
            QFAIL("accepted a fractional duration");
        } catch (const DocumentError& e) {
            QCOMPARE(QString::fromStdString(e.what()),
                     QStringLiteral("settings.durationFrames: must be an integer (got 300.5)"));
        }
    }

    void aKeyframeTimePastTheEndExtendsTheScene()
    {
        // One rule for typed and dragged times: arrival + hold past the end grows the scene in the
        // same undo step (as Add and K do); undo gives both back.
        Document doc(exampleScene("howdy"));
        const Scene before = doc.scene();
        const Keyframe& k = *before.findKeyframe(6);
        const double arrival = static_cast<double>(before.settings.durationFrames) + 20.0;
        auto* set = new SetField(&doc, ItemKind::Keyframe, 6, keyframe_fields::arrival.info, arrival);
        const auto needed = static_cast<std::int64_t>(std::ceil(arrival + k.hold.durationFrames)) + 1;
        QCOMPARE(set->extendedTo(), std::optional<std::int64_t>(needed));
        QVERIFY(set->text().contains(QStringLiteral("scene extended to %1 frames").arg(needed)));
        doc.undoStack()->push(set);
        QCOMPARE(doc.undoStack()->count(), 1);
        QCOMPARE(doc.scene().settings.durationFrames, needed);
        QCOMPARE(doc.scene().findKeyframe(6)->arrival, arrival);
        doc.undoStack()->undo();
        QVERIFY(doc.scene() == before);
        // Inside the scene nothing grows.
        auto* inside = new SetField(&doc, ItemKind::Keyframe, 6, keyframe_fields::holdDuration.info, 10);
        QCOMPARE(inside->extendedTo(), std::nullopt);
        delete inside;
    }

    void setValueMergesADrag()
    {
        Document doc(exampleScene("howdy"));
        const Scene before = doc.scene();
        for (int i = 1; i <= 20; ++i)
            doc.undoStack()->push(SetField::fromJson(&doc, ItemKind::Force, 2, "strength", 1.0 + 0.05 * i, 1));
        doc.undoStack()->push(SetField::fromJson(&doc, ItemKind::Force, 3, "linear", 0.7, 1));
        QCOMPARE(doc.undoStack()->count(), 2);
        QCOMPARE(doc.scene().findForce(2)->def.strength, 2.0);
        doc.undoStack()->undo();
        doc.undoStack()->undo();
        QVERIFY(doc.scene() == before);
    }

    void moveKeyframeMergesAndUndoes()
    {
        Document doc(exampleScene("image-morph"));
        const Scene before = doc.scene();
        for (int i = 0; i < 5; ++i)
            doc.undoStack()->push(new MoveKeyframe(&doc, 20, 2));
        QCOMPARE(doc.undoStack()->count(), 1);
        QCOMPARE(doc.scene().findKeyframe(20)->activation, 30.0);
        QCOMPARE(doc.scene().findKeyframe(20)->arrival, 80.0);
        doc.undoStack()->undo();
        QVERIFY(doc.scene() == before);
        QVERIFY_THROWS_EXCEPTION(DocumentError, MoveKeyframe(&doc, 20, -100));
        QVERIFY_THROWS_EXCEPTION(DocumentError, MoveKeyframe(&doc, 20, 0.3));
    }

    void changeEventsAreTyped()
    {
        Document doc(exampleScene("howdy"));
        QSignalSpy spy(&doc, &Document::changed);
        doc.undoStack()->push(SetField::fromJson(&doc, ItemKind::Keyframe, 6, "arrival", 150));
        QCOMPARE(spy.count(), 1);
        auto e = spy.takeFirst().at(0).value<ChangeEvent>();
        QCOMPARE(e.kind, ItemKind::Keyframe);
        QCOMPARE(e.action, ChangeAction::Modified);
        QCOMPARE(e.id, 6u);
        QCOMPARE(e.property, QStringLiteral("arrival"));
        QCOMPARE(e.firstFrame, 55);
        QVERIFY(e.affectsSimulation);

        // A shape's first frame is its earliest user's activation.
        doc.undoStack()->push(SetField::fromJson(&doc, ItemKind::Shape, 5, "text.text", "Hi"));
        e = spy.takeFirst().at(0).value<ChangeEvent>();
        QCOMPARE(e.kind, ItemKind::Shape);
        QCOMPARE(e.firstFrame, 55);

        doc.undoStack()->push(SetField::fromJson(&doc, ItemKind::Force, 2, "name", "swirl"));
        e = spy.takeFirst().at(0).value<ChangeEvent>();
        QVERIFY(!e.affectsSimulation);

        doc.undoStack()->push(new RemoveItem(&doc, ItemKind::Keyframe, 6));
        e = spy.takeFirst().at(0).value<ChangeEvent>();
        QCOMPARE(e.action, ChangeAction::Removed);
        QCOMPARE(e.firstFrame, 55);
        QCOMPARE(spy.count(), 0);
    }

    void obstaclesAreItemsLikeTheOthers()
    {
        Document doc(exampleScene("howdy"));
        const std::uint32_t shapeId = doc.scene().nextId();
        checkUndoRedo(doc, new AddShape(&doc, square(shapeId)));
        Obstacle circle;
        circle.def.id = shapeId + 1;
        circle.def.kind = sim::ObstacleKind::Circle;
        circle.def.radius = 0.25;
        checkUndoRedo(doc, new AddObstacle(&doc, circle));
        Obstacle polygon;
        polygon.def.id = shapeId + 2;
        polygon.def.kind = sim::ObstacleKind::Polygon;
        polygon.fromShape = shapeId;
        checkUndoRedo(doc, new AddObstacle(&doc, polygon));
        QCOMPARE(doc.scene().obstacles.size(), std::size_t(2));
        QCOMPARE(doc.scene().nextId(), shapeId + 3);
        QVERIFY_THROWS_EXCEPTION(DocumentError, doc.insertItem(circle, -1)); // id in use

        QSignalSpy spy(&doc, &Document::changed);
        checkUndoRedo(doc, SetField::fromJson(&doc, ItemKind::Obstacle, shapeId + 1, "radius", 0.5));
        QCOMPARE(doc.scene().findObstacle(shapeId + 1)->def.radius, 0.5);
        auto e = spy.takeFirst().at(0).value<ChangeEvent>();
        QCOMPARE(e.kind, ItemKind::Obstacle);
        QCOMPARE(e.id, shapeId + 1);
        QCOMPARE(e.property, QStringLiteral("radius"));
        QCOMPARE(e.firstFrame, 0); // free particles meet obstacles from the start
        checkUndoRedo(doc, SetField::fromJson(&doc, ItemKind::Obstacle, shapeId + 1, "center", QJsonArray{0.5, 0.25}));
        QCOMPARE(doc.scene().findObstacle(shapeId + 1)->def.center, sim::Vec3(0.5, 0.25, 0.0));
        try {
            std::unique_ptr<SetField> bad(SetField::fromJson(&doc, ItemKind::Obstacle, shapeId + 1, "friction", 2));
            QFAIL("accepted a friction above 1");
        } catch (const DocumentError& err) {
            QCOMPARE(QString::fromStdString(err.what()), QStringLiteral("obstacles[0].friction: must be in [0, 1] (got 2)"));
        }
        spy.clear();
        // A shape an obstacle uses changes the simulation from the first frame.
        doc.undoStack()->push(new MoveNode(&doc, shapeId, 0, 2, {1.5, 1.5}));
        e = spy.takeFirst().at(0).value<ChangeEvent>();
        QCOMPARE(e.kind, ItemKind::Shape);
        QCOMPARE(e.firstFrame, 0);

        // Removing a shape in use is refused and names the users; nothing is pushed.
        const int commands = doc.undoStack()->count();
        try {
            RemoveItem refused(&doc, ItemKind::Shape, shapeId);
            QFAIL("removed a shape an obstacle uses");
        } catch (const DocumentError& err) {
            QCOMPARE(QString::fromStdString(err.what()),
                     QStringLiteral("shape %1 is used by obstacle %2; remove or change those first").arg(shapeId).arg(shapeId + 2));
        }
        QCOMPARE(doc.undoStack()->count(), commands);
        checkUndoRedo(doc, new RemoveItem(&doc, ItemKind::Obstacle, shapeId + 2));
        checkUndoRedo(doc, new RemoveItem(&doc, ItemKind::Shape, shapeId));
        doc.undoStack()->undo();
        QVERIFY(doc.scene().findShape(shapeId));

        // The same for a keyframe's target and for a morph source.
        QVERIFY_THROWS_EXCEPTION(DocumentError, RemoveItem(&doc, ItemKind::Shape, 5));
        checkUndoRedo(doc, SetField::fromJson(&doc, ItemKind::Keyframe, 6, "target.morphFrom", static_cast<double>(shapeId)));
        QCOMPARE(doc.scene().findKeyframe(6)->target.morphFrom, std::optional<std::uint32_t>(shapeId));
        try {
            RemoveItem refused(&doc, ItemKind::Shape, shapeId);
            QFAIL("removed a morph source");
        } catch (const DocumentError& err) {
            QCOMPARE(QString::fromStdString(err.what()),
                     QStringLiteral("shape %1 is used by keyframe 6; remove or change those first").arg(shapeId));
        }
        QCOMPARE(doc.usersOfShape(5), QStringList{QStringLiteral("keyframe 6")});
        checkUndoRedo(doc, SetField::fromJson(&doc, ItemKind::Keyframe, 6, "plausibility.enabled", true));
        QVERIFY(doc.scene().findKeyframe(6)->plausibility.enabled);
        QVERIFY_THROWS_EXCEPTION(DocumentError, delete SetField::fromJson(&doc, ItemKind::Keyframe, 6, "plausibility.maxAttempts", 65));

        // And it all saves and loads through the document.
        QTemporaryDir dir;
        doc.save(dir.filePath("o.keyswarm"));
        Document other;
        other.load(dir.filePath("o.keyswarm"));
        QVERIFY(other.scene() == doc.scene());
        QCOMPARE(other.scene().obstacles.size(), std::size_t(1));
    }

    void renamingAShapeRenamesWhatIsNamedAfterIt()
    {
        // A keyframe, a source and an obstacle named after the shape they use follow its rename in
        // the same undo step; one renamed by hand, or named after it without using it, does not.
        Scene scene = exampleScene("howdy");
        Shape hi = square(scene.nextId());
        hi.name = "Hi";
        scene.shapes.push_back(hi);
        const auto keyframe = [&](const std::string& name, std::uint32_t shape) {
            Keyframe k;
            k.id = scene.nextId();
            k.name = name;
            k.activation = 10;
            k.arrival = 40;
            k.target.shape = shape;
            scene.keyframes.push_back(k);
            return k.id;
        };
        const std::uint32_t form = keyframe("form Hi", hi.id);
        const std::uint32_t quoted = keyframe("form \"Hi\"", hi.id);
        const std::uint32_t mine = keyframe("my keyframe", hi.id);
        const std::uint32_t other = keyframe("form Hi", scene.shapes.front().id); // another shape's
        Obstacle o;
        o.def.id = scene.nextId();
        o.def.name = "obstacle Hi";
        o.def.kind = sim::ObstacleKind::Polygon;
        o.fromShape = hi.id;
        scene.obstacles.push_back(o);
        Document doc(scene);
        const int steps = doc.undoStack()->count();
        auto* rename = new RenameItem(&doc, ItemKind::Shape, hi.id, QStringLiteral("Hello"));
        QCOMPARE(rename->followers(), 3);
        doc.undoStack()->push(rename);
        QCOMPARE(doc.undoStack()->count(), steps + 1);
        const Scene& s = doc.scene();
        QCOMPARE(s.findShape(hi.id)->name, std::string("Hello"));
        QCOMPARE(s.findKeyframe(form)->name, std::string("form Hello"));
        QCOMPARE(s.findKeyframe(quoted)->name, std::string("form \"Hello\""));
        QCOMPARE(s.findKeyframe(mine)->name, std::string("my keyframe"));
        QCOMPARE(s.findKeyframe(other)->name, std::string("form Hi"));
        QCOMPARE(s.findObstacle(o.def.id)->def.name, std::string("obstacle Hello"));
        doc.undoStack()->undo();
        QVERIFY(doc.scene() == scene);
        doc.undoStack()->redo();
        QCOMPARE(doc.scene().findKeyframe(form)->name, std::string("form Hello"));
        // Renaming something else carries nothing along.
        auto* plain = new RenameItem(&doc, ItemKind::Keyframe, mine, QStringLiteral("formed"));
        QCOMPARE(plain->followers(), 0);
        delete plain;
        QCOMPARE(followedName(QStringLiteral("form Hi"), QStringLiteral("Hi"), QStringLiteral("Yo")),
                 QStringLiteral("form Yo"));
        QVERIFY(followedName(QStringLiteral("formHi"), QStringLiteral("Hi"), QStringLiteral("Yo")).isEmpty());
        QVERIFY(followedName(QStringLiteral("Hi"), QStringLiteral("Hi"), QStringLiteral("Yo")).isEmpty());
    }

    void saveAndLoadThroughTheDocument()
    {
        QTemporaryDir dir;
        Document doc(exampleScene("letter-s"));
        doc.undoStack()->push(SetField::fromJson(&doc, ItemKind::Settings, 0, "durationFrames", 200));
        QVERIFY(!doc.undoStack()->isClean());
        doc.save(dir.filePath("s.keyswarm"));
        QVERIFY(doc.undoStack()->isClean());
        Document other;
        QSignalSpy spy(&other, &Document::changed);
        other.load(dir.filePath("s.keyswarm"));
        QCOMPARE(spy.count(), 1);
        QCOMPARE(spy.at(0).at(0).value<ChangeEvent>().action, ChangeAction::Reset);
        QVERIFY(other.scene() == doc.scene());
        QCOMPARE(other.baseDir().absolutePath(), QDir(dir.path()).absolutePath());
        QVERIFY_THROWS_EXCEPTION(DocumentError, other.load(dir.filePath("missing.keyswarm")));
        QVERIFY(other.scene() == doc.scene());
    }
};

QTEST_GUILESS_MAIN(TestDocumentCommands)
#include "test_document_commands.moc"
