// The field descriptions (document/fields) are the one place a field is spelled: this walks them.
// For every field of every item kind, on every item it means something for: a value inside its
// range is accepted, round-trips write -> read -> equal, and survives undo/redo; a value outside
// is refused with the JSON path (reading a file) and with the label (the editor), and the document
// is unchanged. docs/file-format.md's field
// reference is made from the descriptions.

#include "document/commands/set_camera_command.h"
#include "document/commands/set_field_command.h"
#include "document/examples.h"
#include "document/document.h"
#include "document/document_error.h"
#include "document/fields/field_json.h"
#include "document/fields/item_fields.h"
#include "document/fields/keyframe_fields.h"
#include "document/fields/settings_fields.h"
#include "document/scene_reader.h"
#include "document/scene_writer.h"
#include "field_coverage_scene.h"

#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QHash>
#include <QRegularExpression>
#include <QJsonDocument>
#include <QSet>
#include <QTest>
#include <QUndoStack>

#include <cmath>
#include <memory>

using namespace ks;
using namespace ks::doc;

namespace {

constexpr ItemKind kKinds[] = {ItemKind::Settings, ItemKind::ExportSettings, ItemKind::Source, ItemKind::Force,
                               ItemKind::Shape,    ItemKind::Keyframe,       ItemKind::Obstacle};

std::vector<std::uint32_t> idsOf(const Scene& s, ItemKind kind)
{
    std::vector<std::uint32_t> ids;
    switch (kind) {
    case ItemKind::Settings:
    case ItemKind::ExportSettings: ids.push_back(0); break;
    case ItemKind::Source: for (const auto& x : s.sources) ids.push_back(x.def.id); break;
    case ItemKind::Force: for (const auto& x : s.forces) ids.push_back(x.def.id); break;
    case ItemKind::Shape: for (const auto& x : s.shapes) ids.push_back(x.id); break;
    case ItemKind::Keyframe: for (const auto& x : s.keyframes) ids.push_back(x.id); break;
    case ItemKind::Obstacle: for (const auto& x : s.obstacles) ids.push_back(x.def.id); break;
    }
    return ids;
}

/// Values inside the field's range that differ from `current`, most likely accepted first.
std::vector<FieldValue> insideValues(const FieldInfo& f, const FieldValue& current, const Scene& scene)
{
    std::vector<FieldValue> out;
    const double lo = std::max(f.lo, -10.0), hi = std::min(f.hi, 10.0);
    switch (f.type) {
    case FieldType::Real:
        for (double t : {0.3, 0.7, 0.05})
            out.push_back(lo + (hi - lo) * t);
        break;
    case FieldType::Integer: {
        const std::int64_t c = std::get<std::int64_t>(current);
        for (std::int64_t v : {c + 1, c - 1, static_cast<std::int64_t>(f.lo), static_cast<std::int64_t>(std::min(f.hi, 1e6))})
            if (v >= f.lo && v <= f.hi)
                out.push_back(v);
        break;
    }
    case FieldType::Frames: {
        const double c = std::holds_alternative<double>(current) ? std::get<double>(current) : 10.0;
        for (double v : {c + 1.0, c - 1.0, c + 2.0, 5.0})
            if (v >= 0.0)
                out.push_back(v);
        break;
    }
    case FieldType::Bool: out.push_back(!std::get<bool>(current)); break;
    case FieldType::Enum:
        for (const EnumOption& o : f.options())
            out.push_back(static_cast<std::int64_t>(o.value));
        break;
    case FieldType::Color: out.push_back(Components{0.25, 0.5, 0.75, 0.5}); break;
    case FieldType::Vec2: out.push_back(Components{lo + (hi - lo) * 0.6, lo + (hi - lo) * 0.7, 0.0, 0.0}); break;
    case FieldType::Vec3: out.push_back(Components{lo + (hi - lo) * 0.6, lo + (hi - lo) * 0.7, lo + (hi - lo) * 0.8, 0.0}); break;
    case FieldType::Text:
        out.push_back(QStringLiteral("edited \u00e9"));
        out.push_back(QStringLiteral("preview.mp4"));
        break;
    case FieldType::ShapeRef:
        for (const Shape& s : scene.shapes)
            out.push_back(static_cast<std::int64_t>(s.id));
        break;
    case FieldType::SourceRef:
        for (const Source& s : scene.sources)
            out.push_back(static_cast<std::int64_t>(s.def.id));
        break;
    case FieldType::Curve: out.push_back(std::vector<double>{1.0, 0.25, 0.0}); break;
    case FieldType::Custom: break;
    }
    if (f.optional && !std::holds_alternative<std::monostate>(current))
        out.push_back(FieldValue{});
    std::erase(out, current);
    return out;
}

/// A value just outside the field's range (none when the range is the whole type).
std::optional<FieldValue> outsideValue(const FieldInfo& f)
{
    switch (f.type) {
    case FieldType::Real: return f.lo > -kMaxCoordinate ? FieldValue(f.lo - 1.0) : FieldValue(f.hi * 2.0 + 1.0);
    case FieldType::Integer:
    case FieldType::ShapeRef:
    case FieldType::SourceRef: // below the range, or above it where negative numbers are inside
        return f.lo >= 0 ? FieldValue(static_cast<std::int64_t>(f.lo) - 1) : FieldValue(static_cast<std::int64_t>(f.hi) + 1);
    case FieldType::Frames: return -1.0;
    case FieldType::Color: return Components{0.5, 0.5, 2.0, 1.0};
    case FieldType::Vec2:
    case FieldType::Vec3: return Components{f.lo - 1.0, 0.0, 0.0, 0.0};
    case FieldType::Curve: return std::vector<double>{f.hi + 1.0, 0.0};
    default: return std::nullopt;
    }
}

} // namespace

class TestFieldDescriptions : public QObject
{
    Q_OBJECT

private slots:
    void coverageSceneIsValid()
    {
        const Scene s = testing::fieldCoverageScene();
        checkScene(s);
        QVERIFY(SceneReader::read(SceneWriter::write(s)) == s);
    }

    void everyFieldRoundTripsAndUndoes()
    {
        Document doc(testing::fieldCoverageScene());
        // A rule between fields may refuse every candidate on one item (a filled-shape source must
        // stay "points"); each field must take a new value on some item.
        QSet<const FieldInfo*> exercised;
        for (ItemKind kind : kKinds) {
            for (std::uint32_t id : idsOf(doc.scene(), kind)) {
                for (const FieldInfo* f : fieldsOf(kind)) {
                    if (f->type == FieldType::Custom || f->fixed || !fieldApplies(doc.scene(), kind, id, *f))
                        continue;
                    const Scene before = doc.scene();
                    const FieldValue current = *fieldValue(before, kind, id, *f);
                    bool accepted = false;
                    for (const FieldValue& v : insideValues(*f, current, before)) {
                        std::unique_ptr<SetField> command;
                        try {
                            command = std::make_unique<SetField>(&doc, kind, id, *f, v);
                        } catch (const DocumentError&) {
                            QVERIFY(doc.scene() == before);
                            continue; // a rule between fields refused this one; try the next
                        }
                        doc.undoStack()->push(command.release());
                        const Scene after = doc.scene();
                        QVERIFY2(*fieldValue(after, kind, id, *f) == v, f->key);
                        QVERIFY2(SceneReader::read(SceneWriter::write(after)) == after, f->key);
                        doc.undoStack()->undo();
                        QVERIFY2(doc.scene() == before, f->key);
                        doc.undoStack()->redo();
                        QVERIFY2(doc.scene() == after, f->key);
                        doc.undoStack()->undo();
                        accepted = true;
                        break;
                    }
                    if (accepted)
                        exercised.insert(f);
                }
            }
        }
        QStringList missed;
        for (ItemKind kind : kKinds)
            for (const FieldInfo* f : fieldsOf(kind))
                if (f->type != FieldType::Custom && !f->fixed && !exercised.contains(f))
                    missed << QLatin1String(f->key);
        QVERIFY2(missed.isEmpty(), qPrintable(QStringLiteral("fields the coverage scene never exercised: ") + missed.join(QStringLiteral(", "))));
    }

    void theRenderCameraRoundTripsAndRefusesBadValues()
    {
        Document doc(exampleScene(QStringLiteral("howdy")));
        const QByteArray without = SceneWriter::write(doc.scene());
        QVERIFY(!without.contains("\"camera\"")); // no camera: the file is what it always was

        // Looking straight down with up along the view direction: refused, named, nothing changed.
        render::Camera3D camera;
        camera.position = {0.0, 5.0, 0.0};
        try {
            SetCamera bad(&doc, camera);
            QFAIL("accepted an up parallel to the view direction");
        } catch (const DocumentError& e) {
            QVERIFY2(e.path().endsWith(QStringLiteral("camera.up")), qPrintable(e.path()));
            QVERIFY2(describeError(doc.scene(), e).contains(QStringLiteral("Camera up")),
                     qPrintable(describeError(doc.scene(), e)));
        }
        QCOMPARE(SceneWriter::write(doc.scene()), without);

        camera.up = {0.0, 0.0, -1.0};
        camera.projection = render::Projection::Orthographic;
        camera.orthoHeight = 3.5;
        doc.undoStack()->push(new SetCamera(&doc, camera));
        QCOMPARE(doc.scene().settings.camera, std::optional<render::Camera3D>(camera));
        const QByteArray with = SceneWriter::write(doc.scene());
        QVERIFY(SceneReader::read(with) == doc.scene());
        QCOMPARE(cameraOf(doc.scene().settings).view3d, std::optional<render::Camera3D>(camera));
        doc.undoStack()->undo(); // one step
        QCOMPARE(SceneWriter::write(doc.scene()), without);
        QVERIFY(!cameraOf(doc.scene().settings).view3d);

        // In a file: a field of view outside (0, 180) and a camera target without a camera.
        QJsonObject json = QJsonDocument::fromJson(with).object();
        QJsonObject settings = json.value(QStringLiteral("settings")).toObject();
        QJsonObject cam = settings.value(QStringLiteral("camera")).toObject();
        cam.insert(QStringLiteral("fov"), 180.0);
        settings.insert(QStringLiteral("camera"), cam);
        json.insert(QStringLiteral("settings"), settings);
        try {
            SceneReader::read(QJsonDocument(json).toJson());
            QFAIL("accepted a 180 degree field of view");
        } catch (const DocumentError& e) {
            QVERIFY2(e.path().endsWith(QStringLiteral("camera.fov")), qPrintable(e.path()));
        }
        cam.remove(QStringLiteral("fov"));
        cam.remove(QStringLiteral("position"));
        settings.insert(QStringLiteral("camera"), cam);
        json.insert(QStringLiteral("settings"), settings);
        try {
            SceneReader::read(QJsonDocument(json).toJson());
            QFAIL("accepted camera fields without a camera position");
        } catch (const DocumentError& e) {
            QVERIFY2(e.path().contains(QStringLiteral("camera.")), qPrintable(e.path()));
        }
    }

    void valuesOutsideAreRefusedWithPathAndLabel()
    {
        Document doc(testing::fieldCoverageScene());
        const QByteArray file = SceneWriter::write(doc.scene());
        int checked = 0;
        for (ItemKind kind : kKinds) {
            for (std::uint32_t id : idsOf(doc.scene(), kind)) {
                for (const FieldInfo* f : fieldsOf(kind)) {
                    if (f->type == FieldType::Custom || f->fixed || !fieldApplies(doc.scene(), kind, id, *f))
                        continue;
                    const std::optional<FieldValue> bad = outsideValue(*f);
                    if (!bad)
                        continue;
                    const QString path = pathOf(itemPath(doc.scene(), kind, id), *f);
                    // The editor: refused before anything changes, in words.
                    try {
                        SetField command(&doc, kind, id, *f, *bad);
                        QFAIL(qPrintable(QStringLiteral("accepted an out-of-range %1").arg(path)));
                    } catch (const DocumentError& e) {
                        QVERIFY2(e.path().startsWith(path), qPrintable(e.path() + QStringLiteral(" for ") + path));
                        const QString words = describeError(doc.scene(), e);
                        QVERIFY2(words.contains(QString::fromUtf8(f->label)), qPrintable(words));
                    }
                    QCOMPARE(SceneWriter::write(doc.scene()), file);
                    // A file: refused with the JSON path.
                    QJsonObject json = QJsonDocument::fromJson(file).object();
                    const QStringList keys = path.split(QLatin1Char('.'));
                    std::function<QJsonValue(QJsonValue, qsizetype)> put = [&](QJsonValue at, qsizetype i) -> QJsonValue {
                        const QString k = keys[i];
                        const qsizetype bracket = k.indexOf(QLatin1Char('['));
                        const QString name = bracket < 0 ? k : k.left(bracket);
                        QJsonObject o = at.toObject();
                        QJsonValue child = o.value(name);
                        if (bracket >= 0) {
                            QJsonArray a = child.toArray();
                            const int index = k.mid(bracket + 1).chopped(1).toInt();
                            a[index] = put(a[index], i + 1);
                            child = a;
                        } else {
                            child = i + 1 == keys.size() ? writeFieldValue(*bad, *f) : put(child, i + 1);
                        }
                        o.insert(name, child);
                        return o;
                    };
                    json = put(json, 0).toObject();
                    try {
                        SceneReader::read(QJsonDocument(json).toJson());
                        QFAIL(qPrintable(QStringLiteral("a file with an out-of-range %1 was read").arg(path)));
                    } catch (const DocumentError& e) {
                        QVERIFY2(e.path().startsWith(path), qPrintable(e.path() + QStringLiteral(" for ") + path));
                    }
                    ++checked;
                }
            }
        }
        QVERIFY(checked > 100);
    }

    void everyKeyIsSpelledInOneFile()
    {
        // Each field's JSON key is written once, in its description (its kind's table, or
        // common_fields.h for a key several kinds share); the reader, the writer, migrations, the
        // editor and the command line all name it through the description. Other modules' formats
        // (the export manifest, PLY) are not the document and keep their own keys.
        QSet<QString> keys;
        for (ItemKind kind : kKinds)
            for (const FieldInfo* f : fieldsOf(kind))
                keys.insert(QString::fromLatin1(f->key));
        for (const Field<DensityArea>* f : keyframe_fields::areaFields())
            keys.insert(QString::fromLatin1(f->info.key));
        for (const Field<render::CameraKey>* f : settings_fields::cameraKeyFields())
            keys.insert(QString::fromLatin1(f->info.key));
        QVERIFY(keys.size() > 100);

        const QDir root(qEnvironmentVariable("KEYSWARM_SOURCE_DIR"));
        QVERIFY2(root.exists(QStringLiteral("core/document/fields")), "KEYSWARM_SOURCE_DIR is not the source tree");
        // Enum values are spelled in scene_enums.h; some are words that are also keys ("count").
        const QString enumSpellings = QStringLiteral("core/document/scene_enums.h");
        // The kind of item called "shape" (document.cpp's kindName) is not the source's field.
        // The quick scene's error path "target" names its option, and the JSON progress lines of
        // the command line have a "frame" of their own: neither is the document.
        // An animation's keys have a "frame" of their own (animation_json.h), not the camera key's.
        // The wedge's own wedge.json has a "size", its labels name a path's last key, and "png" is
        // a file extension there.
        const QSet<QString> notKeys{QStringLiteral("core/document/document.cpp:shape"),
                                    QStringLiteral("core/document/animation_json.cpp:frame"),
                                    QStringLiteral("core/document/quick_scene.cpp:target"),
                                    QStringLiteral("app/progress_reporter.h:frame"),
                                    QStringLiteral("app/wedge_command.cpp:size"),
                                    QStringLiteral("app/wedge_command.cpp:strength"),
                                    QStringLiteral("app/wedge_command.cpp:png")};
        QHash<QString, QStringList> filesOf;
        for (const QString& dir : {QStringLiteral("core/document"), QStringLiteral("ui"), QStringLiteral("app")}) {
            QDirIterator it(root.filePath(dir), {QStringLiteral("*.h"), QStringLiteral("*.cpp")}, QDir::Files,
                            QDirIterator::Subdirectories);
            while (it.hasNext()) {
                const QString path = it.next();
                const QString rel = root.relativeFilePath(path);
                if (rel == enumSpellings)
                    continue;
                QFile file(path);
                QVERIFY(file.open(QIODevice::ReadOnly));
                const QString text = QString::fromUtf8(file.readAll());
                // Character literals are skipped so that '"' does not pair quotes wrongly.
                static const QRegularExpression quoted(QStringLiteral("'(?:[^'\\\\]|\\\\.)'|(tr\\(|translate\\(\"[^\"]*\", )?\"((?:[^\"\\\\\\n]|\\\\.)*)\""));
                for (auto m = quoted.globalMatch(text); m.hasNext();) {
                    const QRegularExpressionMatch hit = m.next();
                    // Words an artist reads (tr("shape")) are labels, not keys.
                    if (hit.capturedLength(1) == 0 && hit.capturedLength(2) > 0 && keys.contains(hit.captured(2)) && !filesOf[hit.captured(2)].contains(rel)
                        && !notKeys.contains(rel + QLatin1Char(':') + hit.captured(2)))
                        filesOf[hit.captured(2)].append(rel);
                }
            }
        }
        QStringList wrong;
        for (const QString& key : keys) {
            const QStringList files = filesOf.value(key);
            if (files.size() != 1 || !files.front().startsWith(QStringLiteral("core/document/fields/")))
                wrong.append(QStringLiteral("\"%1\" in %2").arg(key, files.join(QStringLiteral(", "))));
        }
        wrong.sort();
        QVERIFY2(wrong.isEmpty(), qPrintable(QStringLiteral("keys not spelled once in fields/: ") + wrong.join(QStringLiteral("; "))));
    }

    void everyFieldHasHelpText()
    {
        // The inspector's tooltip and the docs' "what it does" column: one sentence per field of
        // every table (density areas and camera keys included), never the label again.
        std::vector<std::pair<QString, const FieldInfo*>> all;
        for (ItemKind kind : kKinds)
            for (const FieldInfo* f : fieldsOf(kind))
                all.emplace_back(QString::number(static_cast<int>(kind)), f);
        for (const Field<DensityArea>* f : keyframe_fields::areaFields())
            all.emplace_back(QStringLiteral("area"), &f->info);
        for (const Field<render::CameraKey>* f : settings_fields::cameraKeyFields())
            all.emplace_back(QStringLiteral("camera key"), &f->info);
        QStringList wrong;
        for (const auto& [where, f] : all) {
            const QString help = QString::fromUtf8(f->help).trimmed();
            const QString label = QString::fromUtf8(f->label).trimmed();
            const QString name = where + QLatin1Char(' ') + QLatin1String(f->key);
            if (help.isEmpty())
                wrong << name + QStringLiteral(": no help text");
            else if (help.compare(label, Qt::CaseInsensitive) == 0
                     || help.compare(label + QLatin1Char('.'), Qt::CaseInsensitive) == 0)
                wrong << name + QStringLiteral(": help is the label again");
            else if (!help.endsWith(QLatin1Char('.')))
                wrong << name + QStringLiteral(": help is not a sentence (no full stop)");
        }
        QVERIFY2(wrong.isEmpty(), qPrintable(wrong.join(QStringLiteral("; "))));
        QVERIFY(all.size() > 150);
    }

    void docsTablesAreTheDescriptions()
    {
        // docs/file-format.md's field reference is made from the descriptions. Regenerate it with
        // KEYSWARM_REGENERATE=1 after adding or changing a field.
        const QString path = qEnvironmentVariable("KEYSWARM_SOURCE_DIR") + QStringLiteral("/docs/file-format.md");
        QFile doc(path);
        QVERIFY(doc.open(QIODevice::ReadOnly));
        QString text = QString::fromUtf8(doc.readAll());
        doc.close();
        const QString begin = QStringLiteral("<!-- field reference: made from core/document/fields by test_field_descriptions -->\n");
        const QString end = QStringLiteral("<!-- end of field reference -->");
        const qsizetype from = text.indexOf(begin), to = text.indexOf(end);
        QVERIFY2(from >= 0 && to > from, "docs/file-format.md has no field reference block");
        const QString wanted = fieldReferenceMarkdown();
        const QString current = text.mid(from + begin.size(), to - from - begin.size());
        if (current != wanted && qEnvironmentVariableIntValue("KEYSWARM_REGENERATE")) {
            text.replace(from + begin.size(), to - from - begin.size(), wanted);
            QVERIFY(doc.open(QIODevice::WriteOnly | QIODevice::Truncate));
            doc.write(text.toUtf8());
            return;
        }
        QVERIFY2(current == wanted, "docs/file-format.md's field reference differs from the descriptions: "
                                    "run test_field_descriptions with KEYSWARM_REGENERATE=1");
    }
};

QTEST_GUILESS_MAIN(TestFieldDescriptions)
#include "test_field_descriptions.moc"
