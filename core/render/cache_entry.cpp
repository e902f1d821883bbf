#include "render/cache_entry.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace ks::render {

namespace {

bool setReason(QString* reason, const QString& text)
{
    if (reason)
        *reason = text;
    return false;
}

/// What a non-regular file is, for "not a regular file (...)".
QString kindOf(mode_t mode)
{
    if (S_ISDIR(mode))
        return QStringLiteral("a directory");
    if (S_ISFIFO(mode))
        return QStringLiteral("a FIFO");
    if (S_ISCHR(mode) || S_ISBLK(mode))
        return QStringLiteral("a device");
    if (S_ISSOCK(mode))
        return QStringLiteral("a socket");
    return QStringLiteral("not a plain file");
}

QString outside()
{
    return QStringLiteral("leads outside the cache folder (a symbolic link); refused");
}

/// A descriptor that closes itself.
struct Descriptor
{
    int fd = -1;
    ~Descriptor()
    {
        if (fd >= 0)
            ::close(fd);
    }
};

} // namespace

std::optional<CacheEntry> CacheEntry::check(const QString& folder, const QString& name, QString* reason)
{
    CacheEntry entry;
    entry.path = QDir(folder).filePath(name);
    const QFileInfo info(entry.path);
    // A dangling link says no more than a missing file: where it points is none of the cache's business.
    if (!info.exists()) {
        setReason(reason, QStringLiteral("no such file"));
        return std::nullopt;
    }
    const QString root = QFileInfo(folder).canonicalFilePath();
    entry.resolved = info.canonicalFilePath();
    const QString prefix = root.endsWith(QLatin1Char('/')) ? root : root + QLatin1Char('/');
    if (root.isEmpty() || entry.resolved.isEmpty() || !entry.resolved.startsWith(prefix)) {
        setReason(reason, outside());
        return std::nullopt;
    }
    struct stat st = {};
    if (::stat(QFile::encodeName(entry.resolved).constData(), &st) != 0) {
        setReason(reason, QStringLiteral("no such file"));
        return std::nullopt;
    }
    if (!S_ISREG(st.st_mode)) {
        setReason(reason, QStringLiteral("not a regular file (%1)").arg(kindOf(st.st_mode)));
        return std::nullopt;
    }
    entry.size = static_cast<qint64>(st.st_size);
    return entry;
}

std::optional<QByteArray> CacheEntry::read(const QString& folder, const QString& name, qint64 maxBytes,
                                           QString* reason)
{
    const std::optional<CacheEntry> entry = check(folder, name, reason);
    if (!entry)
        return std::nullopt;
    // O_NOFOLLOW: the canonical path has no link in its last part, unless one was swapped in since.
    // O_NONBLOCK: a FIFO swapped in since cannot hold the open.
    Descriptor file;
    file.fd = ::open(QFile::encodeName(entry->resolved).constData(), O_RDONLY | O_NONBLOCK | O_NOFOLLOW | O_CLOEXEC);
    if (file.fd < 0) {
        setReason(reason, errno == ELOOP ? outside()
                                         : QStringLiteral("cannot read (%1)").arg(QString::fromLocal8Bit(std::strerror(errno))));
        return std::nullopt;
    }
    struct stat st = {};
    if (::fstat(file.fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        setReason(reason, QStringLiteral("not a regular file (%1)").arg(kindOf(st.st_mode)));
        return std::nullopt;
    }
    if (static_cast<qint64>(st.st_size) > maxBytes) {
        setReason(reason, QStringLiteral("%1 bytes, more than a cache file may hold (%2 bytes)")
                              .arg(static_cast<qint64>(st.st_size))
                              .arg(maxBytes));
        return std::nullopt;
    }
    QByteArray bytes;
    bytes.resize(static_cast<qsizetype>(st.st_size));
    qsizetype done = 0;
    // The size fstat gave bounds the read: a file that grows meanwhile is read as it was.
    while (done < bytes.size()) {
        const ssize_t n = ::read(file.fd, bytes.data() + done, static_cast<std::size_t>(bytes.size() - done));
        if (n < 0 && errno == EINTR)
            continue;
        if (n < 0) {
            setReason(reason, QStringLiteral("cannot read (%1)").arg(QString::fromLocal8Bit(std::strerror(errno))));
            return std::nullopt;
        }
        if (n == 0)
            break;
        done += n;
    }
    bytes.truncate(done);
    return bytes;
}

} // namespace ks::render
