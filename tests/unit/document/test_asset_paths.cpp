// Asset paths: the editor keeps them absolute in memory; a save writes those below the document's
// folder relative to it, keeps the others absolute and names them, and embeds what only Qt's
// resources hold (a bundled example's image), so a document saved anywhere opens anywhere.
#include "document/asset_paths.h"
#include "document/document.h"
#include "document/examples.h"
#include "document/scene_builder.h"
#include "document/scene_reader.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

using namespace ks;
using namespace ks::doc;

namespace {

Shape svgShape(std::uint32_t id, const QString& file)
{
    Shape s;
    s.id = id;
    s.name = "art";
    s.origin = ShapeOrigin::Svg;
    s.asset.file = file;
    return s;
}

QJsonObject readJson(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? QJsonDocument::fromJson(f.readAll()).object() : QJsonObject();
}

QString svgFileOf(const QJsonObject& doc, int shape)
{
    return doc[QStringLiteral("shapes")].toArray()[shape].toObject()[QStringLiteral("svg")].toObject()[QStringLiteral("file")].toString();
}

} // namespace

class TestAssetPaths : public QObject
{
    Q_OBJECT

private slots:
    void savedRelativeBelowTheFolderAbsoluteElsewhere()
    {
        QTemporaryDir project, elsewhere;
        QVERIFY(QDir().mkpath(project.filePath(QStringLiteral("art"))));
        const QString svg = QStringLiteral("<svg xmlns='http://www.w3.org/2000/svg' width='10' height='10'>"
                                           "<rect width='10' height='10'/></svg>");
        for (const QString& path : {project.filePath(QStringLiteral("art/inside.svg")), elsewhere.filePath(QStringLiteral("outside.svg"))}) {
            QFile f(path);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(svg.toUtf8());
        }
        Scene scene;
        scene.settings.durationFrames = 10;
        scene.shapes.push_back(svgShape(1, project.filePath(QStringLiteral("art/inside.svg"))));
        scene.shapes.push_back(svgShape(2, elsewhere.filePath(QStringLiteral("outside.svg"))));
        Document doc(scene);
        const QString path = project.filePath(QStringLiteral("shot.keyswarm"));
        const QStringList outside = doc.save(path);
        QCOMPARE(outside, QStringList{QDir::cleanPath(elsewhere.filePath(QStringLiteral("outside.svg")))});
        const QJsonObject json = readJson(path);
        QCOMPARE(svgFileOf(json, 0), QStringLiteral("art/inside.svg"));
        QCOMPARE(svgFileOf(json, 1), QDir::cleanPath(elsewhere.filePath(QStringLiteral("outside.svg"))));
        QVERIFY(doc.scene() == scene); // the model keeps its absolute paths

        // Opened again, the paths are absolute; saved into art/ the inside file is rebased to sit
        // beside it, and the saved document resolves.
        Document again;
        again.load(path);
        QCOMPARE(again.scene().shapes[0].asset.file, QDir::cleanPath(project.filePath(QStringLiteral("art/inside.svg"))));
        const QString moved = project.filePath(QStringLiteral("art/shot-v2.keyswarm"));
        QCOMPARE(again.save(moved).size(), 1);
        QCOMPARE(svgFileOf(readJson(moved), 0), QStringLiteral("inside.svg"));
        const Scene reread = SceneReader::readFile(moved);
        QVERIFY_THROWS_NO_EXCEPTION(resolveShape(reread, 0, QFileInfo(moved).absoluteDir()));
        // Saving what was read, unchanged, writes the same bytes.
        Document roundTrip;
        roundTrip.load(moved);
        const QString copy = project.filePath(QStringLiteral("art/shot-v3.keyswarm"));
        roundTrip.save(copy);
        QFile a(moved), b(copy);
        QVERIFY(a.open(QIODevice::ReadOnly) && b.open(QIODevice::ReadOnly));
        QCOMPARE(a.readAll(), b.readAll());
    }

    void aBundledExamplesAssetsAreEmbeddedWhenSavedElsewhere()
    {
        Document doc(exampleScene(QStringLiteral("image-morph")));
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("morph.keyswarm"));
        Scene resolved = doc.scene();
        makeAssetPathsAbsolute(resolved, exampleDir()); // what the editor does for an example
        Document editor(resolved);
        editor.save(path);
        const Scene reread = SceneReader::readFile(path);
        bool embedded = false;
        for (std::size_t i = 0; i < reread.shapes.size(); ++i) {
            if (reread.shapes[i].origin != ShapeOrigin::Image)
                continue;
            embedded = reread.shapes[i].asset.embedded();
            QVERIFY_THROWS_NO_EXCEPTION(resolveShape(reread, i, dir.path()));
        }
        QVERIFY(embedded);
    }

    void theSoundtrackIsRebasedLikeTheOtherAssets()
    {
        // A sound is never embedded: below the folder it becomes relative, elsewhere it stays
        // absolute and is named; one in Qt's resources keeps its name.
        QTemporaryDir project, elsewhere;
        Scene scene;
        scene.settings.audioFile = QStringLiteral("sound/music.wav");
        makeAssetPathsAbsolute(scene, QDir(project.path()));
        QCOMPARE(scene.settings.audioFile, QDir(project.path()).absoluteFilePath(QStringLiteral("sound/music.wav")));
        Scene saved = scene;
        QVERIFY(makeAssetPathsRelative(saved, QDir(project.path())).isEmpty());
        QCOMPARE(saved.settings.audioFile, QStringLiteral("sound/music.wav"));

        const QString outside = QDir(elsewhere.path()).absoluteFilePath(QStringLiteral("song.flac"));
        scene.settings.audioFile = outside;
        QCOMPARE(makeAssetPathsRelative(scene, QDir(project.path())), QStringList{outside});
        QCOMPARE(scene.settings.audioFile, outside);

        scene.settings.audioFile = QStringLiteral(":/examples/beat.wav");
        QVERIFY(makeAssetPathsRelative(scene, QDir(project.path())).isEmpty());
        QCOMPARE(scene.settings.audioFile, QStringLiteral(":/examples/beat.wav"));
    }
};

QTEST_GUILESS_MAIN(TestAssetPaths)
#include "test_asset_paths.moc"
