#include "sound_driver_menu.h"

#include "document/commands/audio_driver_commands.h"
#include "document/commands/set_field_command.h"
#include "document/document.h"
#include "document/document_error.h"
#include "document/fields/item_fields.h"
#include "document/fields/settings_fields.h"
#include "sound_driver_dialog.h"

#include <QMenu>
#include <QUndoStack>
#include <QWidget>

namespace ks::ui {

SoundDriverMenu::SoundDriverMenu(doc::Document* document, QWidget* parent)
    : QObject(parent), m_document(document), m_parent(parent)
{}

template <class Make> void SoundDriverMenu::push(Make make)
{
    try {
        m_document->undoStack()->push(make());
    } catch (const doc::DocumentError& e) {
        emit refused(doc::describeError(m_document->scene(), e));
    }
}

void SoundDriverMenu::popup(doc::ItemKind kind, std::uint32_t id, const doc::FieldInfo& field,
                            const sim::AnimationValue& value,
                            const QPoint& globalPos)
{
    auto* menu = new QMenu(m_parent);
    menu->setObjectName(QStringLiteral("soundDriverMenu"));
    menu->setAttribute(Qt::WA_DeleteOnClose);
    menu->setToolTipsVisible(true);
    const doc::FieldInfo* f = &field;
    if (!doc::fieldDriver(m_document->scene(), kind, id, field)) {
        QAction* drive = menu->addAction(tr("Drive with Sound…"));
        drive->setObjectName(QStringLiteral("actionDriveWithSound"));
        const bool sound = !m_document->scene().settings.audioFile.isEmpty();
        drive->setEnabled(sound);
        drive->setToolTip(
            sound ? tr("Make %1 follow the soundtrack: a band, the loudness, onsets or beats")
                        .arg(QString::fromUtf8(field.label))
                  : tr("Import a soundtrack first (File > Import Audio): a field follows the sound"));
        connect(drive, &QAction::triggered, this,
                [this, kind, id, f, value] { openDialog(kind, id, *f, value); });
    } else {
        QAction* edit = menu->addAction(tr("Edit Driver…"));
        edit->setObjectName(QStringLiteral("actionEditDriver"));
        connect(edit, &QAction::triggered, this,
                [this, kind, id, f, value] { openDialog(kind, id, *f, value); });
        QAction* bake = menu->addAction(tr("Bake to Keys"));
        bake->setObjectName(QStringLiteral("actionBakeDriver"));
        bake->setToolTip(tr("Replace the driver by ordinary keys, one per frame where the sound changes, "
                            "then editable in the graph editor"));
        connect(bake, &QAction::triggered, this, [this, kind, id, f] {
            push([&] { return doc::bakeDriverToKeys(m_document, kind, id, *f); });
        });
        QAction* remove = menu->addAction(tr("Remove Driver"));
        remove->setObjectName(QStringLiteral("actionRemoveDriver"));
        remove->setToolTip(tr("A plain value again: the driver's Min"));
        connect(remove, &QAction::triggered, this,
                [this, kind, id, f] { push([&] { return doc::removeDriver(m_document, kind, id, *f); }); });
    }
    menu->popup(globalPos);
}

void SoundDriverMenu::openDialog(doc::ItemKind kind, std::uint32_t id, const doc::FieldInfo& field,
                                 const sim::AnimationValue& value)
{
    const doc::Scene& scene = m_document->scene();
    const sim::AudioDriver* now = doc::fieldDriver(scene, kind, id, field);
    auto* dialog =
        new SoundDriverDialog(field, scene.settings, now ? *now : firstDriver(field, value), m_parent);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->setWindowModality(Qt::WindowModal);
    const doc::FieldInfo* f = &field;
    connect(dialog, &QDialog::accepted, this, [this, dialog, kind, id, f] {
        const sim::AudioDriver d = dialog->driver();
        const sim::AudioDriver* before = doc::fieldDriver(m_document->scene(), kind, id, *f);
        const bool driverChanged = !before || !(*before == d);
        const doc::Settings& s = m_document->scene().settings;
        const double low = dialog->lowHz(), high = dialog->highHz();
        const bool bandsChanged = low != s.audioLowHz || high != s.audioHighHz;
        if (!driverChanged && !bandsChanged)
            return; // OK on an unchanged driver: no step
        if (!bandsChanged) {
            push([&] { return doc::driveWithSound(m_document, kind, id, *f, d); });
            return;
        }
        // The scene's cut-offs and the driver in one undo step. Each edit is checked on the document
        // as the one before left it: the cut-off that keeps low < high on the way goes first.
        const doc::FieldInfo* lowField = &doc::settings_fields::audioLowHz.info;
        const doc::FieldInfo* highField = &doc::settings_fields::audioHighHz.info;
        QUndoStack* undo = m_document->undoStack();
        undo->beginMacro(driverChanged ? (before ? tr("Edit the Sound Driver of %1 and the Bands")
                                                 : tr("Drive %1 with Sound and Set the Bands"))
                                             .arg(QString::fromUtf8(f->label))
                                       : tr("Set the Sound Bands"));
        try {
            const bool lowFirst = low < s.audioHighHz;
            for (int i = 0; i < 2; ++i) {
                const bool setLow = (i == 0) == lowFirst;
                const double value = setLow ? low : high;
                if (value != (setLow ? m_document->scene().settings.audioLowHz : m_document->scene().settings.audioHighHz))
                    undo->push(new doc::SetField(m_document, doc::ItemKind::Settings, 0, setLow ? *lowField : *highField, value));
            }
            if (driverChanged)
                undo->push(doc::driveWithSound(m_document, kind, id, *f, d));
            undo->endMacro();
        } catch (const doc::DocumentError& e) {
            undo->endMacro();
            undo->undo(); // what was set of it
            emit refused(doc::describeError(m_document->scene(), e));
        }
    });
    dialog->open();
}

} // namespace ks::ui
