#pragma once

#include "document/change_event.h"
#include "document/fields/field.h"
#include "sim/plausibility_def.h"

#include <QHash>
#include <QJsonValue>
#include <QWidget>
#include <optional>
#include <vector>

class QFormLayout;
class QLabel;
class QScrollArea;
class QToolButton;

namespace ks::doc {
class Document;
}

namespace ks::ui {

class DensityAreasEditor;
class LightsEditor;
class FieldEditor;
class KeyButton;
class SoundDriverMenu;
class DriverPreview;

/// Properties of the selected item (or the scene settings), built from the document's field
/// descriptions (doc::fieldsOf): one row per field that means something for the item, labelled in
/// words, with the editor its type calls for (field_editor.h), grouped under the field's section.
/// Every edit is a typed doc::SetField command, checked as reading a file would check it: a
/// refused value shows the message in words ("Keyframe “form Hi”: Arrival must be after
/// activation") and the row snaps back. Edits keep the scroll position. Each row's tooltip is its
/// field's help text. Section headings fold (a click on the heading); tuning most scenes leave
/// alone (FieldInfo::advanced: r min, the plausibility search, morph matching) sits under a folded
/// "Advanced" heading after the other rows, and a keyframe's plausibility figures under a folded
/// "Diagnostics" one. What is folded is kept while the same item is shown, not across items.
class Inspector : public QWidget
{
    Q_OBJECT
public:
    explicit Inspector(doc::Document* document, QWidget* parent = nullptr);

    /// Show an item; ItemKind::Settings (id ignored) shows the scene settings.
    void showItem(doc::ItemKind kind, std::uint32_t id);
    doc::ItemKind kind() const { return m_kind; }
    std::uint32_t itemId() const { return m_id; }
    /// The last refused edit's message ("" after a successful one).
    QString lastError() const;

    /// Applies one edit as the widgets do (tests and scripted use): the field by its key, the value
    /// as JSON. False with lastError() set when the document refuses it.
    bool edit(const QString& key, const QJsonValue& value);
    /// The shown keyframe's plausibility figures at the playhead (nothing: not simulated yet).
    void setDiagnostics(const std::optional<sim::KeyframeDiagnostics>& diagnostics);
    /// What the diagnostics panel says ("" while it is hidden: not a position/density keyframe),
    /// folded or not.
    QString diagnosticsText() const;
    /// The heading buttons of the shown sections, "Advanced" and "Diagnostics" included (object
    /// names "section:Hold and release", "section:Advanced", "section:Diagnostics").
    QList<QToolButton*> sectionHeadings() const;
    /// The playhead: animated fields show their value there, the key buttons whether a key is
    /// there, and an edit of an animated field keys it there (auto-key).
    void setCurrentFrame(int frame);
    int currentFrame() const { return m_frame; }
    /// What the driven fields' boxes show (tests wait for its analysis).
    DriverPreview* driverPreview() const { return m_driverPreview; }
    /// The key button of an animatable field (object name "key:<field key>"), nullptr when none.
    KeyButton* keyButton(const QString& key) const;

private:
    bool apply(const doc::FieldInfo& field, const doc::FieldValue& value);
    /// The key button's click: keys the field at the playhead or removes the key there.
    void toggleKey(const doc::FieldInfo& field);
    /// The field's sound menu (SoundDriverMenu) at `globalPos`.
    void soundMenu(const doc::FieldInfo& field, const QPoint& globalPos);
    void rebuild();
    void refresh();
    void onChanged(const doc::ChangeEvent& event);
    std::vector<const doc::FieldInfo*> shownFields() const;
    QToolButton* addHeading(QFormLayout* form, const QString& section, bool foldedFirst);
    void addRow(QFormLayout* form, const doc::FieldInfo& f, std::vector<QWidget*>& rows);
    void fold(const QString& section, bool folded);

    doc::Document* m_document;
    doc::ItemKind m_kind = doc::ItemKind::Settings;
    std::uint32_t m_id = 0;
    QLabel* m_title = nullptr;
    QLabel* m_error = nullptr;
    QScrollArea* m_scroll = nullptr;
    QWidget* m_form = nullptr;
    QLabel* m_diagnostics = nullptr;
    QToolButton* m_diagnosticsHeading = nullptr;
    /// Per section shown: its heading and the rows under it (field widgets or whole-row widgets).
    struct Section
    {
        QString name;
        QToolButton* heading = nullptr;
        std::vector<QWidget*> rows;
    };
    std::vector<Section> m_sections;
    QHash<QString, bool> m_folded; ///< section name -> folded, for the item shown
    std::vector<const doc::FieldInfo*> m_shown;
    std::vector<FieldEditor*> m_editors;
    DensityAreasEditor* m_areas = nullptr; ///< a density keyframe's target areas
    std::vector<std::pair<const doc::FieldInfo*, KeyButton*>> m_keyButtons;
    int m_frame = 0;
    LightsEditor* m_lights = nullptr;         ///< the volumetric look's lights
    SoundDriverMenu* m_soundDrivers = nullptr; ///< Drive with Sound… on a number's key button
    DriverPreview* m_driverPreview = nullptr;   ///< a driven field's value at the playhead
};

} // namespace ks::ui
