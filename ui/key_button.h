#pragma once

#include "graph_editor/animated_fields.h"

#include <QToolButton>

namespace ks::ui {

/// The inspector's key button beside an animatable field (After Effects' stopwatch, Blender's
/// keyframe dot): a hollow diamond while the field holds a plain value, a diamond outline while it
/// is animated with no key at the playhead, a filled diamond on a key, a sound wave while the field
/// follows the soundtrack (issue 28). A click keys the value at the playhead (or removes the key
/// there); the inspector gives a right-click the field's sound menu (SoundDriverMenu).
class KeyButton : public QToolButton
{
    Q_OBJECT
public:
    explicit KeyButton(QWidget* parent = nullptr);
    void setState(KeyState state);
    KeyState state() const { return m_state; }
    QSize sizeHint() const override { return {22, 22}; }

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    KeyState m_state = KeyState::Plain;
};

} // namespace ks::ui
