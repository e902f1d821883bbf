#pragma once

#include "document/change_event.h"
#include "document/fields/field.h"
#include "sim/animation.h"

#include <QObject>
#include <QPoint>

class QWidget;

namespace ks::doc {
class Document;
}

namespace ks::ui {

/// The sound menu of an animatable number field (issue 28), on its key button's right-click (and
/// its click while the field is driven), as Blender's "Add Driver" sits on a property's
/// right-click: "Drive with Sound…" (disabled, with a tooltip saying to import audio first, while
/// the document has no soundtrack), or on a driven field "Edit Driver…", "Bake to Keys" and
/// "Remove Driver". Each is one undo step (document/commands/audio_driver_commands.h); the dialog
/// is SoundDriverDialog, window-modal and not blocking. Object names: soundDriverMenu,
/// actionDriveWithSound, actionEditDriver, actionBakeDriver, actionRemoveDriver.
class SoundDriverMenu : public QObject
{
    Q_OBJECT
public:
    SoundDriverMenu(doc::Document* document, QWidget* parent);

    /// Pops the field's menu up at `globalPos` (not blocking); `value` is the field's value now, a
    /// new driver's first Min.
    void popup(doc::ItemKind kind, std::uint32_t id, const doc::FieldInfo& field, const sim::AnimationValue& value,
               const QPoint& globalPos);

signals:
    /// An action the document refused (the soundtrack cannot be decoded...), in words.
    void refused(const QString& message);

private:
    void openDialog(doc::ItemKind kind, std::uint32_t id, const doc::FieldInfo& field,
                    const sim::AnimationValue& value);
    template <class Make> void push(Make make);

    doc::Document* m_document;
    QWidget* m_parent;
};

} // namespace ks::ui
