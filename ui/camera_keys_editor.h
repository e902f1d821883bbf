#pragma once

#include "render/camera_path.h"

#include <QWidget>
#include <vector>

class QVBoxLayout;

namespace ks::doc {
class Document;
}

namespace ks::ui {

/// The inspector's rows for the document camera's keys (doc::settings_fields::cameraKeys): one row
/// per key with its frame and eye, and a Remove button (one doc::ChangeCameraKeys step). Keys are
/// made from the viewport (View > Set Camera Key at Current Frame); with none, a line says how.
class CameraKeysEditor : public QWidget
{
    Q_OBJECT
public:
    CameraKeysEditor(doc::Document* document, QWidget* parent);

    /// Shows the document's keys (the rows are rebuilt when they changed).
    void sync();

signals:
    /// A change the document refused, and why in words (doc::describeError).
    void refused(const QString& message);

private:
    void rebuildRows();
    void removeKey(std::int64_t frame);

    doc::Document* m_document;
    QVBoxLayout* m_rows = nullptr;
    std::vector<render::CameraKey> m_shown;
};

} // namespace ks::ui
