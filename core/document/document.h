#pragma once

#include "document/change_event.h"
#include "document/scene.h"

#include <QDir>
#include <QObject>
#include <QString>
#include <QStringList>
#include <QUndoStack>

#include <variant>

namespace ks::doc {

/// One model item of any kind, as the commands move it around.
using Item = std::variant<Source, Force, Shape, Keyframe, Obstacle>;

ItemKind kindOf(const Item& item);
std::uint32_t idOf(const Item& item);

/// The editor's document: owns the Scene and the QUndoStack, and emits exactly one changed() per
/// model change. Every edit goes through a QUndoCommand (commands/); the mutators below are public
/// only so that the commands can reach them.
class Document : public QObject
{
    Q_OBJECT
public:
    explicit Document(QObject* parent = nullptr);
    explicit Document(Scene scene, QObject* parent = nullptr);

    const Scene& scene() const { return m_scene; }
    QUndoStack* undoStack() { return &m_undo; }

    /// The file it was loaded from / saved to ("" for a new document).
    const QString& filePath() const { return m_filePath; }
    /// Folder that relative assets resolve against (the file's folder; current dir when unsaved).
    QDir baseDir() const;

    /// Replaces the whole scene (clears undo history); emits a Reset change.
    void resetScene(Scene scene, const QString& filePath = {});
    /// SceneReader::readFile + resetScene. Throws DocumentError; the document is unchanged then.
    void load(const QString& path);
    /// SceneWriter::writeFile of the scene with its asset files relative to the file's folder where
    /// they lie below it (makeAssetPathsRelative); marks the undo stack clean. Returns the asset
    /// files outside that folder (kept absolute). Throws DocumentError.
    QStringList save(const QString& path);

    /// Earliest frame an item influences (a keyframe's activation, a source's start, ...; an
    /// obstacle: 0; a shape: the earliest keyframe, source or obstacle that uses it).
    std::int64_t firstFrameOf(const Item& item) const;

    // --- Model mutators: for commands/ only. Each emits one changed(). ---
    /// Inserts at index (clamped) in the item's list. The id must be unused.
    void insertItem(const Item& item, int index);
    /// Removes the item; returns it and its index. Throws DocumentError for an unknown id.
    std::pair<Item, int> takeItem(ItemKind kind, std::uint32_t id);
    /// Moves the item to `index` (clamped) in its list; returns its old index. One Modified change
    /// from the item's first frame (the order matters where it overlaps others: attribute keyframes
    /// apply in list order, sources emit in it).
    int moveItem(ItemKind kind, std::uint32_t id, int index);
    /// Replaces the item with the same kind and id.
    void replaceItem(const Item& item, const QString& property);
    void replaceSettings(const Settings& settings, const QString& property);
    void replaceExportSettings(const ExportSettings& settings, const QString& property);

    /// A copy of the item (throws DocumentError for an unknown id).
    Item item(ItemKind kind, std::uint32_t id) const;
    /// What uses shape `id` (sources' fromShape, keyframe targets, morph sources, density areas,
    /// attribute colours, obstacles), as "keyframe 6" ..., empty when nothing does.
    QStringList usersOfShape(std::uint32_t id) const;

signals:
    void changed(const ks::doc::ChangeEvent& event);

private:
    Scene m_scene;
    QUndoStack m_undo;
    QString m_filePath;
};

} // namespace ks::doc
