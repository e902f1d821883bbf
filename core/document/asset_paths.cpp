#include "document/asset_paths.h"

#include <QFile>
#include <QFileInfo>

namespace ks::doc {

namespace {

bool inResources(const QString& file)
{
    return file.startsWith(QLatin1String(":/"));
}

/// Each asset of the scene's shapes that names a file (the others have nothing to rebase).
template <typename F>
void forEachFileAsset(Scene& scene, F&& f)
{
    for (Shape& s : scene.shapes)
        for (Asset* a : {&s.asset, &s.text.fontFile})
            if (!a->embedded() && !a->file.isEmpty())
                f(s, *a);
}

/// `file` resolved against `base`: a bundled example's assets live in Qt's resources
/// (":/examples/..."), others on disk.
void makeAbsolute(QString& file, const QDir& base)
{
    if (inResources(file) || !QFileInfo(file).isRelative())
        return;
    file = inResources(base.path()) ? base.filePath(file) : QDir::cleanPath(base.absoluteFilePath(file));
}

/// `file` relative to `folder` (`root`, clean and absolute) when it lies below it; otherwise it is
/// added to `outside`.
void makeRelative(QString& file, const QDir& folder, const QString& root, QStringList& outside)
{
    if (QFileInfo(file).isRelative())
        return; // already relative to the document (a document never opened in the editor)
    const QString clean = QDir::cleanPath(file);
    if (clean.startsWith(root + QLatin1Char('/')))
        file = folder.relativeFilePath(clean);
    else if (!outside.contains(clean))
        outside << clean;
}

} // namespace

void makeAssetPathsAbsolute(Scene& scene, const QDir& base)
{
    forEachFileAsset(scene, [&](Shape&, Asset& a) { makeAbsolute(a.file, base); });
    if (!scene.settings.audioFile.isEmpty())
        makeAbsolute(scene.settings.audioFile, base);
}

QStringList makeAssetPathsRelative(Scene& scene, const QDir& folder)
{
    QStringList outside;
    const QString root = QDir::cleanPath(folder.absolutePath());
    forEachFileAsset(scene, [&](Shape& shape, Asset& a) {
        if (inResources(a.file)) {
            QFile f(a.file);
            if (f.open(QIODevice::ReadOnly))
                a.data = f.readAll();
            if (!a.embedded())
                return;
            if (&a == &shape.asset && shape.origin == ShapeOrigin::Mesh && shape.mesh.format.isEmpty())
                shape.mesh.format = QFileInfo(a.file).suffix().toLower(); // embedded meshes name their format
            a.file.clear();
            return;
        }
        makeRelative(a.file, folder, root, outside);
    });
    // A sound is never embedded (songs are large): one inside Qt's resources keeps its ":/" name,
    // which Keyswarm itself reads.
    QString& audio = scene.settings.audioFile;
    if (!audio.isEmpty() && !inResources(audio))
        makeRelative(audio, folder, root, outside);
    return outside;
}

} // namespace ks::doc
