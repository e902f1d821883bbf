#include "version.h"

#include <QCoreApplication>
#include <QTextStream>

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("keyswarm"));
    QCoreApplication::setApplicationVersion(ks::versionString());
    QTextStream out(stdout);
    const QStringList args = QCoreApplication::arguments();
    if (args.contains(QStringLiteral("--version"))) {
        out << "keyswarm " << ks::versionString() << Qt::endl;
        return 0;
    }
    out << "keyswarm " << ks::versionString() << ": the editor and render commands are not built yet"
        << Qt::endl;
    return 1;
}
