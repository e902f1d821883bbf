#include "document/examples.h"

#include "document/document_error.h"
#include "document/scene_reader.h"

namespace ks::doc {

QStringList exampleNames()
{
    return {QStringLiteral("howdy"), QStringLiteral("letter-s"), QStringLiteral("image-morph"),
            QStringLiteral("morph-square-triangle"), QStringLiteral("obstacles"), QStringLiteral("torus")};
}

QDir exampleDir()
{
    return QDir(QStringLiteral(":/examples"));
}

QString examplePath(const QString& name)
{
    return QStringLiteral(":/examples/%1.keyswarm").arg(name);
}

Scene exampleScene(const QString& name)
{
    if (!exampleNames().contains(name))
        throw DocumentError(QString(), QStringLiteral("no example named \"%1\" (known: %2)")
                                           .arg(name, exampleNames().join(QStringLiteral(", "))));
    return SceneReader::readFile(examplePath(name));
}

} // namespace ks::doc
