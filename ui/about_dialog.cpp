#include "about_dialog.h"

#include "version.h"

#include <QDialogButtonBox>
#include <QFile>
#include <QLabel>
#include <QTextBrowser>
#include <QVBoxLayout>

// The versions the build found (ui/sources.cmake); empty when it does not say.
#ifndef KEYSWARM_CGAL_VERSION
#define KEYSWARM_CGAL_VERSION ""
#endif
#ifndef KEYSWARM_EIGEN_VERSION
#define KEYSWARM_EIGEN_VERSION ""
#endif

namespace ks::ui {

namespace {

QString builtWith(const char* version)
{
    return *version ? QObject::tr(" %1").arg(QString::fromLatin1(version)) : QString();
}

} // namespace

AboutDialog::AboutDialog(QWidget* parent) : QDialog(parent), m_summary(new QLabel(this)), m_licences(new QTextBrowser(this))
{
    setObjectName(QStringLiteral("aboutDialog"));
    setWindowTitle(tr("About Keyswarm"));
    m_summary->setObjectName(QStringLiteral("aboutSummary"));
    m_summary->setTextFormat(Qt::RichText);
    m_summary->setWordWrap(true);
    m_summary->setText(tr("<h2>Keyswarm %1</h2><p>Keyframed particle effects: smoke and sand that form shapes "
                          "and still move under real physics (after Dingle &amp; Keyser, <i>Keyframing "
                          "Particles of Physically Based Systems</i>, 2005).</p>")
                           .arg(versionString().toHtmlEscaped()));

    QFile license(QStringLiteral(":/LICENSE"));
    const QString mit = license.open(QIODevice::ReadOnly) ? QString::fromUtf8(license.readAll()) : QString();
    // What each library's own licence file says (Debian 12's copyright files for the versions
    // Keyswarm builds against); Qt's version is the one running.
    const QString libraries =
        tr("<h3>Libraries</h3><ul>"
           "<li><b>Qt %1</b>: GNU LGPL v3 (or GPL v2 / v3), The Qt Company</li>"
           "<li><b>CGAL%2</b>: the packages Keyswarm uses (2D triangulations, arrangements, polygon mesh "
           "processing, AABB trees) under the GNU GPL v3 or later; its kernel and support library under the "
           "GNU LGPL v3 or later</li>"
           "<li><b>Eigen%3</b>: Mozilla Public License 2.0</li>"
           "<li><b>OpenEXR</b>: BSD 3-Clause, Contributors to the OpenEXR Project</li>"
           "<li><b>OpenVDB</b>: Mozilla Public License 2.0, Contributors to the OpenVDB Project</li>"
           "<li><b>oneTBB</b>: Apache License 2.0, Intel Corporation</li>"
           "<li><b>zlib</b>: zlib licence, Jean-loup Gailly and Mark Adler</li>"
           "<li><b>libdeflate</b> (when built with it): MIT, Eric Biggers</li>"
           "</ul>")
            .arg(QString::fromLatin1(qVersion()), builtWith(KEYSWARM_CGAL_VERSION), builtWith(KEYSWARM_EIGEN_VERSION));
    m_licences->setObjectName(QStringLiteral("aboutLicences"));
    m_licences->setOpenExternalLinks(true);
    m_licences->setHtml(tr("<h3>Keyswarm</h3><pre>%1</pre>%2").arg(mit.toHtmlEscaped(), libraries));

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::close);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(m_summary);
    layout->addWidget(m_licences, 1);
    layout->addWidget(buttons);
    resize(560, 560);
}

QString AboutDialog::summary() const
{
    return m_summary->text();
}

QString AboutDialog::licences() const
{
    return m_licences->toPlainText();
}

} // namespace ks::ui
