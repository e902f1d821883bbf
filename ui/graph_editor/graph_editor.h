#pragma once

#include "document/change_event.h"
#include "graph_editor/easing.h"
#include "sim/animation.h"

#include <QStringList>
#include <QWidget>
#include <cstdint>
#include <memory>
#include <vector>

class QDoubleSpinBox;
class QLabel;
class QToolButton;

namespace ks::doc {
class Document;
struct FieldInfo;
}

namespace ks::ui {

class GraphView;
class UndoGesture;

/// The Graph Editor dock's contents: the curves of the shown item's animated fields (the selected
/// item's; the scene settings' when nothing is selected; only a field's when its row is selected
/// on the timeline) in a GraphView, and a bar with the easing
/// presets for the selected keys, the selected key's frame and value, and Frame All. Every gesture
/// (a drag of keys or a handle, a preset, a typed frame or value, deleting keys) is one undo step
/// of the document's commands.
class GraphEditor : public QWidget
{
    Q_OBJECT
public:
    explicit GraphEditor(doc::Document* document, QWidget* parent = nullptr);
    ~GraphEditor() override;

    /// The item whose curves are shown (Settings: the scene's look and camera fields), of only the
    /// fields named in `fields` (their keys, as the timeline's field rows name them) when it is not
    /// empty: a timeline field row's, the look lane's. showItem(kind, id) shows all again.
    void showItem(doc::ItemKind kind, std::uint32_t id, const QStringList& fields = {});
    /// The fields the shown curves are limited to (empty: every animated field of the item).
    const QStringList& fieldFilter() const { return m_filter; }
    doc::ItemKind kind() const { return m_kind; }
    std::uint32_t itemId() const { return m_id; }
    void setCurrentFrame(int frame);

    GraphView* view() const { return m_view; }
    /// The preset buttons (object names "graphEaseLinear", "graphEaseIn", ...).
    QToolButton* presetButton(Easing easing) const;
    QDoubleSpinBox* frameBox() const { return m_frameBox; }
    QDoubleSpinBox* valueBox() const { return m_valueBox; }
    /// The field of each shown channel, in the view's order.
    const std::vector<const doc::FieldInfo*>& fields() const { return m_fields; }

signals:
    void message(const QString& text);

private:
    void refresh();
    void applyPreset(Easing easing);
    void showSelectedKey();
    void typeKey(bool frame);
    void pushAnimation(int channel, const sim::Animation& animation, int gesture, const QString& text);

    doc::Document* m_document;
    doc::ItemKind m_kind = doc::ItemKind::Settings;
    std::uint32_t m_id = 0;
    QStringList m_filter;
    GraphView* m_view = nullptr;
    QDoubleSpinBox* m_frameBox = nullptr;
    QDoubleSpinBox* m_valueBox = nullptr;
    QLabel* m_keyLabel = nullptr;
    std::vector<QToolButton*> m_presets;
    std::vector<const doc::FieldInfo*> m_fields;
    std::unique_ptr<UndoGesture> m_gesture;
    bool m_refreshing = false;
};

} // namespace ks::ui
