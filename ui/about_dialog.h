#pragma once

#include <QDialog>

class QLabel;
class QTextBrowser;

namespace ks::ui {

/// Help > About Keyswarm: the version (ks::versionString(), the project's), what Keyswarm is, and
/// the licences: Keyswarm's own (LICENSE, MIT, compiled in) and those of the libraries it is built
/// on (Qt, CGAL, Eigen, OpenEXR, OpenVDB, oneTBB, zlib, libdeflate) with the versions it was built
/// against where the build knows them.
class AboutDialog : public QDialog
{
    Q_OBJECT
public:
    explicit AboutDialog(QWidget* parent = nullptr);

    /// The heading: name, version, one line on what it does.
    QString summary() const;
    /// The licences' text as shown.
    QString licences() const;

private:
    QLabel* m_summary;
    QTextBrowser* m_licences;
};

} // namespace ks::ui
