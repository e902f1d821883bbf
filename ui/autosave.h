#pragma once

#include <QLockFile>
#include <QObject>
#include <QString>
#include <QStringList>
#include <QTimer>
#include <memory>

namespace ks::doc {
class Document;
}

namespace ks::ui {

/// A recovery file left by an editor that did not exit cleanly.
struct RecoveryFile
{
    QString path;         ///< the autosaved .keyswarm
    QString originalPath; ///< what the document was saved as ("" when never saved)
    QString savedAt;      ///< ISO time of the autosave
};

/// Every `interval` (30 s by default) writes the document, when it changed since the last write,
/// to a recovery file in the app data folder. The file is guarded by a lock held for the life of
/// the process: a recovery file whose lock is stale (its editor was killed or crashed) is offered
/// at the next start; a clean exit removes it.
class Autosave : public QObject
{
    Q_OBJECT
public:
    /// `folder` empty: <AppDataLocation>/recovery.
    explicit Autosave(doc::Document* document, const QString& folder = {}, QObject* parent = nullptr);
    ~Autosave() override;

    void setInterval(int ms) { m_timer.setInterval(ms); }
    int interval() const { return m_timer.interval(); }
    QString folder() const { return m_folder; }
    /// This session's recovery file.
    QString recoveryPath() const { return m_path; }

    /// Writes now if the document changed since the last write; true when a file was written.
    bool saveNow();
    /// Removes this session's recovery file (after a save or on a clean exit).
    void discard();

    /// Recovery files of sessions that are no longer running.
    static QList<RecoveryFile> orphans(const QString& folder = {});
    /// Deletes an orphan (after it was restored or declined).
    static void remove(const RecoveryFile& file);
    static QString defaultFolder();

signals:
    void saved(const QString& path);
    void failed(const QString& message);

private:
    doc::Document* m_document;
    QString m_folder;
    QString m_path;
    std::unique_ptr<QLockFile> m_lock;
    QTimer m_timer;
    int m_savedIndex = -1; // undo index at the last write (-1: nothing written yet)
};

} // namespace ks::ui
