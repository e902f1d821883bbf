#include "importers/svg_document.h"

#include "importers/import_error.h"

#include <QFile>
#include <QXmlStreamReader>

namespace ks::importers {

namespace {

void checkXml(const QByteArray& data, const std::string& name)
{
    QXmlStreamReader xml(data);
    bool sawSvg = false;
    while (!xml.atEnd()) {
        xml.readNext();
        if (xml.isStartElement() && !sawSvg) {
            if (xml.name() != QLatin1String("svg"))
                throw ImportError(name + ": root element is <" + xml.name().toString().toStdString() +
                                  ">, not <svg>");
            sawSvg = true;
        }
    }
    if (xml.hasError()) {
        throw ImportError(name + ": broken XML at line " + std::to_string(xml.lineNumber()) + ", column " +
                          std::to_string(xml.columnNumber()) + ": " + xml.errorString().toStdString());
    }
    if (!sawSvg)
        throw ImportError(name + ": no <svg> element");
}

} // namespace

SvgDocument openSvg(const SvgDef& def)
{
    SvgDocument doc;
    doc.name = def.data.isEmpty() ? "SVG file " + def.file.toStdString() : std::string("SVG data");
    QByteArray data = def.data;
    if (data.isEmpty()) {
        QFile f(def.file);
        if (!f.open(QIODevice::ReadOnly))
            throw ImportError(doc.name + ": cannot read (" + f.errorString().toStdString() + ")");
        data = f.readAll();
    }
    checkXml(data, doc.name);
    doc.renderer = std::make_unique<QSvgRenderer>(data);
    if (!doc.renderer->isValid())
        throw ImportError(doc.name + ": QtSvg cannot parse it");
    doc.viewBox = doc.renderer->viewBoxF();
    if (doc.viewBox.isEmpty())
        doc.viewBox = QRectF(QPointF(0, 0), QSizeF(doc.renderer->defaultSize()));
    if (doc.viewBox.isEmpty())
        throw ImportError(doc.name + ": has neither a viewBox nor a width and height");
    return doc;
}

} // namespace ks::importers
