#pragma once

#include <QDir>
#include <QElapsedTimer>
#include <QLockFile>
#include <QObject>
#include <QString>
#include <QStringList>
#include <QThreadPool>
#include <QTimer>
#include <functional>
#include <memory>
#include <optional>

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
    QString assetDir;     ///< the folder the document's relative asset names were made absolute from
};

/// Keeps a recovery copy of the document a moment after every edit: each change restarts a short
/// debounce (`debounceMs`, 1.5 s), and a stream of edits (a long drag) is still written at least
/// every `maxDelayMs` (5 s). The document is serialised on the UI thread (it is not thread-safe)
/// and written with QSaveFile on a worker thread, so a big scene never stalls the editor and a
/// crash mid-write leaves the previous copy whole. The file is guarded by a lock held for the life
/// of the process: a recovery file whose lock is stale (its editor was killed or crashed) is
/// offered at the next start. The copy stays until the document is saved (or back at its saved
/// state), the editor exits cleanly, or a restored orphan is adopted by adopt().
class Autosave : public QObject
{
    Q_OBJECT
public:
    /// `folder` empty: <AppDataLocation>/recovery.
    explicit Autosave(doc::Document* document, const QString& folder = {}, QObject* parent = nullptr);
    ~Autosave() override;

    void setDebounce(int ms) { m_debounce.setInterval(ms); }
    int debounceMs() const { return m_debounce.interval(); }
    void setMaxDelay(int ms) { m_maxDelayMs = ms; }
    int maxDelayMs() const { return m_maxDelayMs; }
    QString folder() const { return m_folder; }
    /// The folder the document's relative asset names are relative to (the editor's asset folder:
    /// the document's own, or the examples' for an example). The recovery copy lives elsewhere, so
    /// it names those files absolutely and validates and opens on its own. Default: the
    /// document's folder, or the current one for a document never saved.
    void setAssetDir(std::function<QDir()> assetDir) { m_assetDir = std::move(assetDir); }
    /// This session's recovery file.
    QString recoveryPath() const { return m_path; }

    /// Queues a write of the document if it changed since the last one; true when queued.
    /// saved() follows once the file is on disk.
    bool saveNow();
    /// Waits for queued writes to reach the disk.
    void flush();
    /// Removes this session's recovery file (after a save or on a clean exit).
    void discard();
    /// The document now holds what `orphan` recovered: writes this session's copy, waits for it,
    /// and only then deletes the orphan, so the work is on disk at every moment.
    void adopt(const RecoveryFile& orphan);

    /// Recovery files of sessions that are no longer running.
    static QList<RecoveryFile> orphans(const QString& folder = {});
    /// Deletes an orphan (after it was restored or declined).
    static void remove(const RecoveryFile& file);
    static QString defaultFolder();

signals:
    void saved(const QString& path);
    void failed(const QString& message);

private:
    struct Snapshot
    {
        QByteArray scene;
        QByteArray meta;
    };
    void onChanged();
    /// The document and its metadata as bytes (UI thread; the model is not thread-safe).
    std::optional<Snapshot> snapshot();
    /// Any thread: "" or why it failed.
    static QString write(const QString& path, const Snapshot& snapshot);

    doc::Document* m_document;
    QString m_folder;
    QString m_path;
    std::unique_ptr<QLockFile> m_lock;
    QTimer m_debounce;
    QElapsedTimer m_pendingSince; // first change not yet written (invalid: none)
    int m_maxDelayMs = 5000;
    bool m_dirty = false; // changed since the last queued write
    QThreadPool m_writer; // one thread: writes land in the order they were queued
    std::function<QDir()> m_assetDir;
};

} // namespace ks::ui
