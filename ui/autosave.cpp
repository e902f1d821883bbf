#include "autosave.h"

#include "document/document.h"
#include "document/document_error.h"
#include "document/scene_writer.h"

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLockFile>
#include <QSaveFile>
#include <QStandardPaths>
#include <QUndoStack>
#include <QUuid>

namespace ks::ui {

namespace {

constexpr int kDefaultDebounceMs = 1500;

QString metaPathOf(const QString& recovery)
{
    return recovery + QStringLiteral(".json");
}

QString lockPathOf(const QString& recovery)
{
    return recovery + QStringLiteral(".lock");
}

/// Runs on the writer thread; "" or the reason it failed.
QString writeAtomically(const QString& path, const QByteArray& bytes)
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return QObject::tr("%1: %2").arg(QDir::toNativeSeparators(path), file.errorString());
    if (file.write(bytes) != bytes.size() || !file.commit())
        return QObject::tr("%1: %2").arg(QDir::toNativeSeparators(path), file.errorString());
    return {};
}

/// Lock files of sessions that died before writing any copy (a crash at start): nothing to recover,
/// so they go. A lock that is still held, or that guards a copy, stays.
void removeStaleLocks(const QDir& dir)
{
    for (const QString& name : dir.entryList({QStringLiteral("session-*.keyswarm.lock")}, QDir::Files)) {
        const QString recovery = dir.filePath(name.chopped(5)); // without ".lock"
        if (QFileInfo::exists(recovery))
            continue;
        QLockFile lock(dir.filePath(name));
        lock.setStaleLockTime(0);
        if (lock.tryLock(0)) // the owner is gone (a live one holds it)
            lock.unlock();   // unlock removes the file
    }
}

} // namespace

QString Autosave::defaultFolder()
{
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/recovery");
}

Autosave::Autosave(doc::Document* document, const QString& folder, QObject* parent)
    : QObject(parent), m_document(document), m_folder(folder.isEmpty() ? defaultFolder() : folder)
{
    QDir().mkpath(m_folder);
    const QString session = QUuid::createUuid().toString(QUuid::WithoutBraces);
    m_path = m_folder + QStringLiteral("/session-") + session + QStringLiteral(".keyswarm");
    m_lock = std::make_unique<QLockFile>(lockPathOf(m_path));
    m_lock->setStaleLockTime(0); // held for the whole session; only a dead owner makes it stale
    m_lock->tryLock(0);
    removeStaleLocks(QDir(m_folder));
    m_writer.setMaxThreadCount(1);
    m_writer.setObjectName(QStringLiteral("keyswarm-autosave"));
    m_debounce.setSingleShot(true);
    m_debounce.setInterval(kDefaultDebounceMs);
    connect(&m_debounce, &QTimer::timeout, this, &Autosave::saveNow);
    connect(m_document, &doc::Document::changed, this, &Autosave::onChanged);
    connect(m_document->undoStack(), &QUndoStack::cleanChanged, this, &Autosave::onChanged);
}

Autosave::~Autosave()
{
    discard();
}

void Autosave::onChanged()
{
    m_dirty = true;
    if (!m_pendingSince.isValid())
        m_pendingSince.start();
    // Edits in a row (a drag) keep restarting the debounce; the oldest unsaved one bounds the wait.
    if (m_pendingSince.elapsed() >= m_maxDelayMs)
        saveNow();
    else
        m_debounce.start();
}

std::optional<Autosave::Snapshot> Autosave::snapshot()
{
    try {
        Snapshot out;
        out.scene = doc::SceneWriter::write(m_document->scene());
        QJsonObject meta;
        meta.insert(QStringLiteral("originalPath"), m_document->filePath());
        meta.insert(QStringLiteral("savedAt"), QDateTime::currentDateTimeUtc().toString(Qt::ISODate));
        out.meta = QJsonDocument(meta).toJson();
        return out;
    } catch (const doc::DocumentError& e) {
        emit failed(QString::fromStdString(e.what()));
        return std::nullopt;
    }
}

QString Autosave::write(const QString& path, const Snapshot& snapshot)
{
    const QString error = writeAtomically(path, snapshot.scene);
    return error.isEmpty() ? writeAtomically(metaPathOf(path), snapshot.meta) : error;
}

bool Autosave::saveNow()
{
    m_debounce.stop();
    m_pendingSince.invalidate();
    if (!m_dirty)
        return false;
    m_dirty = false;
    if (m_document->undoStack()->isClean()) {
        // What is on disk (or the untouched example) is the document: nothing to recover.
        discard();
        return false;
    }
    std::optional<Snapshot> snap = snapshot();
    if (!snap)
        return false;
    m_writer.start([this, path = m_path, snap = std::move(*snap)] {
        const QString error = write(path, snap);
        // Queued to the UI thread; dropped if this object is gone by then.
        QMetaObject::invokeMethod(this, [this, error, path] {
            if (error.isEmpty())
                emit saved(path);
            else
                emit failed(error);
        });
    });
    return true;
}

void Autosave::flush()
{
    m_writer.waitForDone();
}

void Autosave::discard()
{
    m_debounce.stop();
    m_pendingSince.invalidate();
    m_writer.waitForDone(); // a write still in flight would bring the file back
    QFile::remove(m_path);
    QFile::remove(metaPathOf(m_path));
    m_dirty = false;
}

void Autosave::adopt(const RecoveryFile& orphan)
{
    m_debounce.stop();
    m_pendingSince.invalidate();
    m_writer.waitForDone();
    // Written here, not queued: the orphan may go only once its content is safe in this copy.
    const std::optional<Snapshot> snap = snapshot();
    if (!snap)
        return;
    const QString error = write(m_path, *snap);
    if (!error.isEmpty()) {
        emit failed(error);
        return;
    }
    m_dirty = false;
    if (QFileInfo(orphan.path).absoluteFilePath() != QFileInfo(m_path).absoluteFilePath())
        remove(orphan);
    emit saved(m_path);
}

QList<RecoveryFile> Autosave::orphans(const QString& folder)
{
    const QDir dir(folder.isEmpty() ? defaultFolder() : folder);
    QList<RecoveryFile> out;
    for (const QString& name :
         dir.entryList({QStringLiteral("session-*.keyswarm")}, QDir::Files, QDir::Time)) {
        const QString path = dir.filePath(name);
        QLockFile lock(lockPathOf(path));
        lock.setStaleLockTime(0);
        // The owner holds its lock while running; getting it means the owner is gone.
        if (!lock.tryLock(0))
            continue;
        lock.unlock();
        RecoveryFile r;
        r.path = path;
        QFile meta(metaPathOf(path));
        if (meta.open(QIODevice::ReadOnly)) {
            const QJsonObject o = QJsonDocument::fromJson(meta.readAll()).object();
            r.originalPath = o.value(QStringLiteral("originalPath")).toString();
            r.savedAt = o.value(QStringLiteral("savedAt")).toString();
        }
        out.push_back(r);
    }
    return out;
}

void Autosave::remove(const RecoveryFile& file)
{
    QFile::remove(file.path);
    QFile::remove(metaPathOf(file.path));
    QFile::remove(lockPathOf(file.path));
}

} // namespace ks::ui
