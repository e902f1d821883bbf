#include "importers/svg_document.h"

#include "importers/import_error.h"

#include <QFile>
#include <QXmlStreamReader>

#include <cstdio>
#include <mutex>

namespace ks::importers {

namespace {

/// QtSvg says it cut a path short only in a warning ("Invalid path data; path truncated."). While
/// a thread parses an SVG, the warnings it raises are counted instead of printed; every other
/// message goes to the handler that was there before.
thread_local int* t_truncatedPaths = nullptr;
QtMessageHandler g_previousHandler = nullptr;

void countTruncations(QtMsgType type, const QMessageLogContext& context, const QString& message)
{
    if (t_truncatedPaths && type == QtWarningMsg && context.category && qstrcmp(context.category, "qt.svg") == 0 &&
        message.contains(QLatin1String("path truncated"))) {
        ++*t_truncatedPaths;
        return;
    }
    if (g_previousHandler)
        g_previousHandler(type, context, message);
    else
        std::fputs((qFormatLogMessage(type, context, message) + QLatin1Char('\n')).toLocal8Bit().constData(), stderr);
}

/// Counts QtSvg's truncation warnings on this thread while it lives.
class TruncationCounter
{
public:
    explicit TruncationCounter(int& count)
    {
        static std::once_flag installed;
        std::call_once(installed, [] { g_previousHandler = qInstallMessageHandler(countTruncations); });
        t_truncatedPaths = &count;
    }
    ~TruncationCounter() { t_truncatedPaths = nullptr; }
    TruncationCounter(const TruncationCounter&) = delete;
    TruncationCounter& operator=(const TruncationCounter&) = delete;
};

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
    {
        const TruncationCounter counter(doc.truncatedPaths);
        doc.renderer = std::make_unique<QSvgRenderer>(data);
    }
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
