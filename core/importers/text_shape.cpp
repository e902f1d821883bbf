#include "importers/text_shape.h"

#include "geometry/shape_error.h"
#include "geometry/shape_validation.h"
#include "importers/import_error.h"
#include "importers/painter_path_shape.h"

#include <QFileInfo>
#include <QFont>
#include <QFontDatabase>
#include <QFontInfo>
#include <QFontMetricsF>
#include <QGuiApplication>
#include <QPainterPath>
#include <QRawFont>
#include <QTransform>
#include <cmath>
#include <optional>

namespace ks::importers {
namespace {

// Outlines are taken at a fixed large pixel size and scaled, because QFont sizes are integers
// and hinting at small sizes would distort the curves.
constexpr int kReferencePixels = 512;

std::string describe(const TextDef& def)
{
    return "text \"" + def.text.left(40).toStdString() + "\"";
}

/// A family and, when the user named one, a style of it ("Bold", "Condensed Oblique").
struct FontChoice
{
    QString family;
    QString style;
};

/// The family a user types for a Qt family name: Qt lists a family that two foundries install
/// (the URW fonts as both .t1 and .otf) as "Nimbus Roman [urw]" and "Nimbus Roman [UKWN]".
QString userFamily(const QString& qtFamily)
{
    const qsizetype bracket = qtFamily.lastIndexOf(QLatin1String(" ["));
    return bracket > 0 && qtFamily.endsWith(QLatin1Char(']')) ? qtFamily.left(bracket) : qtFamily;
}

/// Installed families in a fixed order (Qt's depends on fontconfig's), so that the same name picks
/// the same foundry's face on every run.
QStringList installedFamilies()
{
    QStringList families = QFontDatabase::families();
    families.sort(Qt::CaseSensitive);
    return families;
}

/// "DejaVu Sans Bold" names the family "DejaVu Sans" and its style "Bold", as fc-list and font
/// menus print them; the longest installed family that prefixes the name and has that style wins.
std::optional<FontChoice> familyWithStyle(const QString& name, const QStringList& installed)
{
    std::optional<FontChoice> best;
    for (const QString& f : installed) {
        const QString user = userFamily(f);
        if (name.size() <= user.size() + 1 || !name.startsWith(user + QLatin1Char(' '), Qt::CaseInsensitive))
            continue;
        const QString style = name.mid(user.size() + 1).trimmed();
        for (const QString& s : QFontDatabase::styles(f)) {
            if (s.compare(style, Qt::CaseInsensitive) == 0
                && (!best || user.size() > userFamily(best->family).size()))
                best = FontChoice{f, s};
        }
    }
    return best;
}

FontChoice resolveFont(const TextDef& def)
{
    if (!def.fontFile.isEmpty()) {
        if (!QFileInfo::exists(def.fontFile))
            throw ImportError("font file " + def.fontFile.toStdString() + ": does not exist");
        const int id = QFontDatabase::addApplicationFont(def.fontFile);
        const QStringList families = id < 0 ? QStringList() : QFontDatabase::applicationFontFamilies(id);
        if (families.isEmpty())
            throw ImportError("font file " + def.fontFile.toStdString() + ": not a font Qt can load");
        // The file's own face, not its family's regular one: DejaVuSans-Bold.ttf comes out bold.
        const QRawFont face(def.fontFile, kReferencePixels);
        return FontChoice{families.front(), face.isValid() ? face.styleName() : QString()};
    }
    if (def.fontFamily.isEmpty())
        throw ImportError(describe(def) + ": no font family or font file given");
    const QStringList installed = installedFamilies();
    for (const QString& f : installed) {
        if (f.compare(def.fontFamily, Qt::CaseInsensitive) == 0)
            return FontChoice{f, QString()};
    }
    for (const QString& f : installed) {
        if (userFamily(f).compare(def.fontFamily.trimmed(), Qt::CaseInsensitive) == 0)
            return FontChoice{f, QString()};
    }
    if (const auto styled = familyWithStyle(def.fontFamily.trimmed(), installed))
        return *styled;
    throw ImportError("font family \"" + def.fontFamily.toStdString() + "\" is not installed");
}

} // namespace

QPainterPath textOutline(const TextDef& def)
{
    if (!qobject_cast<QGuiApplication*>(QCoreApplication::instance()))
        throw ImportError(describe(def) + ": text import needs a QGuiApplication (fonts)");
    if (!(def.pixelSize > 0.0) || !std::isfinite(def.pixelSize))
        throw ImportError(describe(def) + ": pixelSize must be a positive number");
    if (!(def.flattenTolerance > 0.0) || !std::isfinite(def.flattenTolerance))
        throw ImportError(describe(def) + ": flattenTolerance must be a positive number");
    if (def.weight < 1 || def.weight > 1000)
        throw ImportError(describe(def) + ": weight must be in 1..1000");

    const FontChoice choice = resolveFont(def);
    const QString& family = choice.family;
    QFont font(family);
    font.setPixelSize(kReferencePixels);
    if (choice.style.isEmpty()) {
        font.setWeight(static_cast<QFont::Weight>(def.weight));
        font.setItalic(def.italic);
    } else {
        font.setStyleName(choice.style);
    }
    font.setHintingPreference(QFont::PreferNoHinting);
    font.setStyleStrategy(QFont::NoFontMerging); // a missing glyph must not come from another font
    const QFontInfo info(font);
    if (userFamily(info.family()).compare(userFamily(family), Qt::CaseInsensitive) != 0) {
        throw ImportError("font family \"" + family.toStdString() + "\" resolved to \"" +
                          info.family().toStdString() + "\"");
    }

    const QRawFont raw = QRawFont::fromFont(font);
    for (const char32_t c : def.text.toUcs4()) {
        if (c == U'\n' || QChar::isSpace(c))
            continue;
        if (!raw.supportsCharacter(c)) {
            char code[16];
            std::snprintf(code, sizeof code, "U+%04X", static_cast<unsigned>(c));
            throw ImportError("font \"" + family.toStdString() + "\" has no glyph for " + code + " in " +
                              describe(def));
        }
    }

    const QFontMetricsF metrics(font);
    QPainterPath path;
    const QStringList lines = def.text.split(QLatin1Char('\n'));
    for (qsizetype i = 0; i < lines.size(); ++i)
        path.addText(QPointF(0.0, static_cast<double>(i) * metrics.lineSpacing()), font, lines[i]);
    path.setFillRule(Qt::WindingFill);
    if (path.isEmpty())
        throw ImportError(describe(def) + ": has no glyph area (empty or only spaces)");

    const double scale = def.pixelSize / kReferencePixels;
    QPainterPath scaled = QTransform::fromScale(scale, scale).map(path);
    scaled.setFillRule(Qt::WindingFill);
    return scaled;
}

geometry::Shape textShape(const TextDef& def)
{
    const QPainterPath scaled = textOutline(def);
    const geometry::Shape shape = shapeFromPainterPath(scaled, def.flattenTolerance);
    if (shape.parts.empty())
        throw ImportError(describe(def) + ": has no glyph area (empty or only spaces)");
    try {
        return geometry::normalized(shape);
    } catch (const geometry::ShapeError& e) {
        throw ImportError(describe(def) + " in \"" + resolveFont(def).family.toStdString() + "\": " + e.what());
    }
}

} // namespace ks::importers
