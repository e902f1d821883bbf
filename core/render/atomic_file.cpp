#include "render/atomic_file.h"

#include <QDir>
#include <QSaveFile>

#include <cerrno>
#include <cstring>
#include <unistd.h>

namespace ks::render {

namespace {

bool setError(QString* error, const QString& message)
{
    if (error)
        *error = message;
    return false;
}

/// Why a write came up short. Qt 6.4 reports a write that stops part-way (a full disk) as
/// "Unknown error"; writing the rest straight to the file descriptor gets the system's own reason
/// ("No space left on device"). The file is abandoned afterwards either way.
QString shortWriteReason(QIODevice& device, const QByteArray& bytes, qint64 written)
{
    const QString qtReason = device.errorString();
    auto* file = qobject_cast<QFileDevice*>(&device);
    if (!file || file->handle() < 0 || written < 0 || written >= bytes.size())
        return qtReason;
    errno = 0;
    if (::write(file->handle(), bytes.constData() + written, static_cast<std::size_t>(bytes.size() - written)) >= 0 ||
        errno == 0)
        return qtReason;
    return QString::fromLocal8Bit(std::strerror(errno));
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
            const qint64 written = device.write(bytes);
            if (written == bytes.size())
                return true;
            *writeError = shortWriteReason(device, bytes, written);
            return false;
        },
        error);
}

} // namespace ks::render
