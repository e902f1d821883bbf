#include "document/sprite_asset.h"

#include "document/document_error.h"
#include "document/fields/field_json.h"
#include "document/fields/settings_fields.h"

#include <QFile>
#include <QFileInfo>

namespace ks::doc {

std::shared_ptr<const render::SpriteImage> loadSpriteImage(const Settings& settings, const QDir& baseDir)
{
    if (settings.spriteKind != render::SpriteKind::Image)
        return nullptr;
    const QString root = QStringLiteral("settings");
    const Asset& asset = settings.spriteImage;
    QByteArray bytes = asset.data;
    const QString where = pathOf(root, (asset.embedded() ? settings_fields::spriteData : settings_fields::spriteFile).info);
    if (!asset.embedded()) {
        if (asset.file.isEmpty())
            throw DocumentError(where, QStringLiteral("an image sprite needs a PNG file"));
        const QString resolved = QFileInfo(asset.file).isAbsolute() || asset.file.startsWith(QLatin1String(":/"))
                                     ? asset.file
                                     : baseDir.filePath(asset.file);
        QFile file(resolved);
        if (!QFileInfo(resolved).isFile())
            throw DocumentError(where, QStringLiteral("%1: no such file (looked for %2)").arg(asset.file, resolved));
        if (file.size() > render::SpriteImage::kMaxBytes)
            throw DocumentError(where, QStringLiteral("%1: the image is %2 bytes, more than the limit of %3 MB")
                                           .arg(asset.file)
                                           .arg(file.size())
                                           .arg(render::SpriteImage::kMaxBytes >> 20));
        if (!file.open(QIODevice::ReadOnly))
            throw DocumentError(where, QStringLiteral("%1: cannot open (%2)").arg(asset.file, file.errorString()));
        bytes = file.readAll();
    }
    QString error;
    std::shared_ptr<const render::SpriteImage> image = render::SpriteImage::decode(bytes, &error);
    if (!image)
        throw DocumentError(where, asset.embedded() ? error : asset.file + QStringLiteral(": ") + error);
    return image;
}

} // namespace ks::doc
