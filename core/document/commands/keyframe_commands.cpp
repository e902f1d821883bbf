#include "document/commands/keyframe_commands.h"

#include "document/fields/keyframe_fields.h"

#include "document/document_error.h"

#include <cmath>

namespace ks::doc {

namespace {
constexpr int kMoveKeyframeId = 0x4b46; // QUndoCommand::id(): commands of one id may merge
}

AddKeyframe::AddKeyframe(Document* document, Keyframe keyframe, QUndoCommand* parent)
    : AddItem(document, std::move(keyframe), QObject::tr("Add keyframe"), -1, parent)
{
}

MoveKeyframe::MoveKeyframe(Document* document, std::uint32_t id, double deltaFrames, QUndoCommand* parent)
    : QUndoCommand(QObject::tr("Move keyframe"), parent), m_document(document), m_keyframe(id), m_delta(deltaFrames)
{
    const Keyframe k = std::get<Keyframe>(document->item(ItemKind::Keyframe, id));
    const double sub = document->scene().settings.substeps;
    if (k.activation + deltaFrames < 0.0)
        throw DocumentError(QString::fromLatin1(keyframe_fields::activation.info.key), QStringLiteral("would become negative"));
    if (deltaFrames * sub != std::round(deltaFrames * sub))
        throw DocumentError(QString::fromLatin1(keyframe_fields::activation.info.key), QStringLiteral("the move is off the step grid"));
}

void MoveKeyframe::apply(double delta)
{
    Keyframe k = std::get<Keyframe>(m_document->item(ItemKind::Keyframe, m_keyframe));
    k.activation += delta;
    k.arrival += delta;
    if (k.target.kind == TargetKind::Snapshot)
        k.target.snapshotFrame = std::max(0.0, k.target.snapshotFrame + delta);
    m_document->replaceItem(k, QString::fromLatin1(keyframe_fields::activation.info.key));
}

void MoveKeyframe::redo()
{
    apply(m_delta);
}

void MoveKeyframe::undo()
{
    apply(-m_delta);
}

int MoveKeyframe::id() const
{
    return kMoveKeyframeId;
}

bool MoveKeyframe::mergeWith(const QUndoCommand* other)
{
    const auto* o = static_cast<const MoveKeyframe*>(other);
    if (o->m_keyframe != m_keyframe)
        return false;
    m_delta += o->m_delta;
    return true;
}

} // namespace ks::doc
