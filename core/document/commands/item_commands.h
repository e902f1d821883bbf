#pragma once

#include "document/document.h"

#include <QUndoCommand>

namespace ks::doc {

/// Adds an item of any kind (AddShape, AddSource, AddForce and AddKeyframe are this with a name).
/// The item's id must be unused (Scene::nextId()); references are checked when the scene is built.
class AddItem : public QUndoCommand
{
public:
    AddItem(Document* document, Item item, const QString& text, int index = -1,
            QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    Document* m_document;
    Item m_item;
    int m_index;
};

class AddShape : public AddItem
{
public:
    AddShape(Document* document, Shape shape, QUndoCommand* parent = nullptr);
};

class AddSource : public AddItem
{
public:
    AddSource(Document* document, Source source, QUndoCommand* parent = nullptr);
};

class AddForce : public AddItem
{
public:
    AddForce(Document* document, Force force, QUndoCommand* parent = nullptr);
};

class AddObstacle : public AddItem
{
public:
    AddObstacle(Document* document, Obstacle obstacle, QUndoCommand* parent = nullptr);
};

/// Removes an item by kind and id; undo puts it back at its old index. A shape that a source,
/// keyframe or obstacle still uses is refused (DocumentError from the constructor, nothing pushed).
class RemoveItem : public QUndoCommand
{
public:
    RemoveItem(Document* document, ItemKind kind, std::uint32_t id, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    Document* m_document;
    ItemKind m_kind;
    std::uint32_t m_id;
    std::optional<Item> m_removed;
    int m_index = -1;
};

/// Moves an item to another place in its list (the outliner's Move Up / Move Down); undo moves it
/// back. DocumentError from the constructor for an unknown id.
class MoveItem : public QUndoCommand
{
public:
    MoveItem(Document* document, ItemKind kind, std::uint32_t id, int index, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    Document* m_document;
    ItemKind m_kind;
    std::uint32_t m_id;
    int m_index;
    int m_from = -1;
};

/// Replaces an item with an edited copy of itself (same kind and id): the structural edits no single
/// field describes (a drawn shape's polygons, a density keyframe's areas). Checked in the
/// constructor as reading a file would check it (DocumentError, nothing pushed); undo puts the
/// old value back. Commands of the same non-zero `gesture` on the same item merge.
class ReplaceItem : public QUndoCommand
{
public:
    ReplaceItem(Document* document, Item after, const QString& text, int gesture = 0, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;
    int id() const override;
    bool mergeWith(const QUndoCommand* other) override;

private:
    Document* m_document;
    Item m_before;
    Item m_after;
    int m_gesture;
};

} // namespace ks::doc
