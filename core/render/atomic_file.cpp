#include "render/atomic_file.h"

#include <QDir>
#include <QSaveFile>

namespace ks::render {

namespace {

bool setError(QString* error, const QString& message)
{
    if (error)
        *error = message;
    return false;
}

} // namespace

bool writeFileAtomically(const QString& path, const std::function<bool(QIODevice&, QString*)>& write,
                         QString* error)
{
    const QString shown = QDir::toNativeSeparators(path);
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return setError(error, QStringLiteral("cannot write '%1': %2").arg(shown, file.errorString()));
    QString writeError;
    if (!write(file, &writeError)) {
        file.cancelWriting();
        return setError(error, QStringLiteral("cannot write '%1': %2").arg(shown, writeError));
    }
    // Qt 6.4's commit() renames even when only the final flush fails (e.g. disk full), which
    // would replace a good file with a truncated one: flush and check first.
    if (!file.flush()) {
        const QString reason = file.errorString();
        file.cancelWriting();
        return setError(error, QStringLiteral("cannot write '%1': %2").arg(shown, reason));
    }
    if (!file.commit())
        return setError(error, QStringLiteral("cannot write '%1': %2").arg(shown, file.errorString()));
    return true;
}

bool writeFileAtomically(const QString& path, const QByteArray& bytes, QString* error)
{
    return writeFileAtomically(
        path,
        [&bytes](QIODevice& device, QString* writeError) {
            if (device.write(bytes) == bytes.size())
                return true;
            *writeError = device.errorString();
            return false;
        },
        error);
}

} // namespace ks::render
