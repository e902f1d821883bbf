#pragma once

#include "document/document.h"

#include <QJsonObject>
#include <QJsonValue>
#include <QUndoCommand>

namespace ks::doc {

/// Sets one property of an item (or of the settings) by its JSON path inside the item, e.g.
/// SetValue(doc, ItemKind::Keyframe, 7, "hold.durationFrames", 30). The edited item is re-read
/// through SceneReader, so a bad value throws DocumentError from the constructor (nothing is
/// pushed). Consecutive SetValues of the same item and property merge: a drag is one undo step.
class SetValue : public QUndoCommand
{
public:
    SetValue(Document* document, ItemKind kind, std::uint32_t id, const QString& property,
             const QJsonValue& value, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;
    int id() const override;
    bool mergeWith(const QUndoCommand* other) override;

private:
    void apply(const QJsonObject& json);
    Document* m_document;
    ItemKind m_kind;
    std::uint32_t m_item;
    QString m_property;
    QJsonObject m_before;
    QJsonObject m_after;
};

} // namespace ks::doc
