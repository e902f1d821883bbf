#pragma once

#include "document/change_event.h"
#include "sim/plausibility_def.h"

#include <QJsonObject>
#include <QWidget>
#include <optional>

class QFormLayout;
class QLabel;

namespace ks::doc {
class Document;
}

namespace ks::ui {

/// Properties of the selected item (or the scene settings) with units and ranges. Every edit is
/// a doc::SetValue command, so it is validated by the document's reader (a refused value shows
/// the reader's message and the field snaps back) and consecutive edits of one field merge into
/// one undo step. Known fields come from a table with units, ranges and defaults (the writer omits
/// defaults); any other scalar of the item's JSON is listed under "More".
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

    /// Applies one edit as the widgets do (tests and scripted use): false with lastError() set
    /// when the document refuses it.
    bool edit(const QString& property, const QJsonValue& value);
    /// The shown keyframe's plausibility figures at the playhead (nothing: not simulated yet).
    void setDiagnostics(const std::optional<sim::KeyframeDiagnostics>& diagnostics);
    /// What the diagnostics panel says ("" while it is hidden: not a position/density keyframe).
    QString diagnosticsText() const;

private:
    void rebuild();
    void onChanged(const doc::ChangeEvent& event);
    QJsonObject currentJson() const;

    doc::Document* m_document;
    doc::ItemKind m_kind = doc::ItemKind::Settings;
    std::uint32_t m_id = 0;
    QLabel* m_title = nullptr;
    QLabel* m_error = nullptr;
    QWidget* m_form = nullptr;
    QLabel* m_diagnostics = nullptr;
    bool m_rebuilding = false;
};

} // namespace ks::ui
