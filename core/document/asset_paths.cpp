#include "document/asset_paths.h"

#include "document/scene.h"

#include <QFileInfo>
#include <functional>

namespace ks::doc {

namespace {

/// Every asset of the scene that names a file.
void forEachAssetFile(Scene& scene, const std::function<void(QString&)>& visit)
{
    for (Shape& shape : scene.shapes)
        for (Asset* asset : {&shape.asset, &shape.text.fontFile})
            if (!asset->embedded() && !asset->file.isEmpty())
                visit(asset->file);
}

} // namespace

void makeAssetPathsAbsolute(Scene& scene, const QDir& base)
{
    forEachAssetFile(scene, [&base](QString& file) {
        if (QFileInfo(file).isRelative())
            file = QDir::cleanPath(base.absoluteFilePath(file));
    });
}

void makeAssetPathsRelative(Scene& scene, const QDir& base)
{
    const QString root = QDir::cleanPath(base.absolutePath());
    const QString prefix = root.endsWith(QLatin1Char('/')) ? root : root + QLatin1Char('/');
    forEachAssetFile(scene, [&](QString& file) {
        const QString clean = QDir::cleanPath(file);
        if (QFileInfo(file).isAbsolute() && clean.startsWith(prefix))
            file = clean.mid(prefix.size());
    });
}

} // namespace ks::doc
