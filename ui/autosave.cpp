#include "autosave.h"

#include "document/document.h"
#include "document/document_error.h"
#include "document/scene_writer.h"

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>
#include <QStandardPaths>
#include <QUuid>

namespace ks::ui {

namespace {

constexpr int kDefaultIntervalMs = 30'000;

QString metaPathOf(const QString& recovery)
{
    return recovery + QStringLiteral(".json");
}

QString lockPathOf(const QString& recovery)
{
    return recovery + QStringLiteral(".lock");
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
    m_timer.setInterval(kDefaultIntervalMs);
    connect(&m_timer, &QTimer::timeout, this, &Autosave::saveNow);
    m_timer.start();
}

Autosave::~Autosave()
{
    discard();
}

bool Autosave::saveNow()
{
    QUndoStack* undo = m_document->undoStack();
    if (undo->isClean() || undo->index() == m_savedIndex)
        return false;
    try {
        doc::SceneWriter::writeFile(m_document->scene(), m_path);
    } catch (const doc::DocumentError& e) {
        emit failed(QString::fromStdString(e.what()));
        return false;
    }
    QJsonObject meta;
    meta.insert(QStringLiteral("originalPath"), m_document->filePath());
    meta.insert(QStringLiteral("savedAt"), QDateTime::currentDateTimeUtc().toString(Qt::ISODate));
    QSaveFile file(metaPathOf(m_path));
    if (file.open(QIODevice::WriteOnly)) {
        file.write(QJsonDocument(meta).toJson());
        file.commit();
    }
    m_savedIndex = undo->index();
    emit saved(m_path);
    return true;
}

void Autosave::discard()
{
    QFile::remove(m_path);
    QFile::remove(metaPathOf(m_path));
    m_savedIndex = -1;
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
