#include "document/asset_paths.h"

#include <QFile>
#include <QFileInfo>

namespace ks::doc {

namespace {

bool inResources(const QString& file)
{
    return file.startsWith(QLatin1String(":/"));
}

/// Each asset of the scene's shapes that names a file (the others have nothing to rebase), then
/// the look's sprite image (with no shape).
template <typename F>
void forEachFileAsset(Scene& scene, F&& f)
{
    for (Shape& s : scene.shapes)
        for (Asset* a : {&s.asset, &s.text.fontFile})
            if (!a->embedded() && !a->file.isEmpty())
                f(&s, *a);
    Asset& sprite = scene.settings.spriteImage;
    if (!sprite.embedded() && !sprite.file.isEmpty())
        f(nullptr, sprite);
}

} // namespace

void makeAssetPathsAbsolute(Scene& scene, const QDir& base)
{
    forEachFileAsset(scene, [&](Shape*, Asset& a) {
        if (inResources(a.file) || !QFileInfo(a.file).isRelative())
            return;
        // A bundled example's assets live in Qt's resources (":/examples/..."), others on disk.
        a.file = inResources(base.path()) ? base.filePath(a.file) : QDir::cleanPath(base.absoluteFilePath(a.file));
    });
}

QStringList makeAssetPathsRelative(Scene& scene, const QDir& folder)
{
    QStringList outside;
    const QString root = QDir::cleanPath(folder.absolutePath());
    forEachFileAsset(scene, [&](Shape* shape, Asset& a) {
        if (inResources(a.file)) {
            QFile f(a.file);
            if (f.open(QIODevice::ReadOnly))
                a.data = f.readAll();
            if (!a.embedded())
                return;
            if (shape && &a == &shape->asset && shape->origin == ShapeOrigin::Mesh && shape->mesh.format.isEmpty())
                shape->mesh.format = QFileInfo(a.file).suffix().toLower(); // embedded meshes name their format
            a.file.clear();
            return;
        }
        if (QFileInfo(a.file).isRelative())
            return; // already relative to the document (a document never opened in the editor)
        const QString file = QDir::cleanPath(a.file);
        if (file.startsWith(root + QLatin1Char('/')))
            a.file = folder.relativeFilePath(file);
        else if (!outside.contains(file))
            outside << file;
    });
    return outside;
}

} // namespace ks::doc
