#include "document/fields/field_json.h"

#include <QJsonArray>

#include <cmath>

namespace ks::doc {

namespace {

// Integers in JSON are doubles: beyond 2^53 they are no longer exact.
constexpr double kMaxExactInteger = 9007199254740992.0;
constexpr qsizetype kMaxCurveSamples = 4096;

QString num(double v)
{
    return QString::number(v, 'g', 10);
}

int components(FieldType type)
{
    switch (type) {
    case FieldType::Color: return 4;
    case FieldType::Vec3: return 3;
    case FieldType::Vec2: return 2;
    default: return 0;
    }
}

void checkNumber(double d, const FieldInfo& f, const QString& path)
{
    if (!std::isfinite(d))
        throw DocumentError(path, QStringLiteral("must be a finite number"));
    const bool below = f.loOpen ? !(d > f.lo) : d < f.lo;
    const bool above = f.hiOpen ? !(d < f.hi) : d > f.hi;
    if (below || above)
        throw DocumentError(path, QStringLiteral("must be in %1 (got %2)").arg(rangeText(f), num(d)));
}

void checkWhole(std::int64_t v, const FieldInfo& f, const QString& path)
{
    const double d = static_cast<double>(v);
    if (d < f.lo || d > f.hi)
        throw DocumentError(path, QStringLiteral("must be in %1 (got %2)").arg(rangeText(f)).arg(v));
}

const EnumOption* findOption(const FieldInfo& f, int value)
{
    for (const EnumOption& o : f.options())
        if (o.value == value)
            return &o;
    return nullptr;
}

QString wrongKind(const FieldInfo& f)
{
    switch (f.type) {
    case FieldType::Real: return QStringLiteral("must be a number");
    case FieldType::Frames: return QStringLiteral("must be a number of frames");
    case FieldType::Integer:
    case FieldType::ShapeRef:
    case FieldType::SourceRef: return QStringLiteral("must be an integer");
    case FieldType::Bool: return QStringLiteral("must be true or false");
    case FieldType::Text: return QStringLiteral("must be a string");
    case FieldType::Color:
    case FieldType::Vec2:
    case FieldType::Vec3: return QStringLiteral("must be %1 numbers").arg(components(f.type));
    case FieldType::Curve: return QStringLiteral("must be a list of numbers");
    case FieldType::Enum:
    case FieldType::Custom: break;
    }
    return QStringLiteral("has the wrong kind of value");
}

} // namespace

QString rangeText(const FieldInfo& f)
{
    switch (f.type) {
    case FieldType::Real:
    case FieldType::Integer:
    case FieldType::Color:
    case FieldType::Vec2:
    case FieldType::Vec3:
    case FieldType::Curve:
        return QStringLiteral("%1%2, %3%4")
            .arg(f.loOpen ? QLatin1Char('(') : QLatin1Char('['))
            .arg(num(f.lo), num(f.hi))
            .arg(f.hiOpen ? QLatin1Char(')') : QLatin1Char(']'));
    default:
        return {};
    }
}

FieldValue readFieldValue(const QJsonValue& v, const FieldInfo& f, const QString& path, const FieldContext& context)
{
    if (f.optional && v.isNull())
        return {};
    FieldValue out;
    switch (f.type) {
    case FieldType::Real:
    case FieldType::Frames:
        if (!v.isDouble())
            throw DocumentError(path, QStringLiteral("must be a number, not %1").arg(jsonTypeName(v)));
        out = v.toDouble();
        break;
    case FieldType::Integer:
    case FieldType::ShapeRef:
    case FieldType::SourceRef: {
        if (!v.isDouble())
            throw DocumentError(path, QStringLiteral("must be an integer, not %1").arg(jsonTypeName(v)));
        const double d = v.toDouble();
        if (!std::isfinite(d))
            throw DocumentError(path, QStringLiteral("must be a finite number"));
        if (d != std::floor(d))
            throw DocumentError(path, QStringLiteral("must be an integer (got %1)").arg(num(d)));
        if (d < f.lo || d > f.hi || std::abs(d) > kMaxExactInteger)
            throw DocumentError(path, QStringLiteral("must be in %1 (got %2)").arg(rangeText(f), num(d)));
        out = static_cast<std::int64_t>(d);
        break;
    }
    case FieldType::Bool:
        if (!v.isBool())
            throw DocumentError(path, QStringLiteral("must be true or false, not %1").arg(jsonTypeName(v)));
        out = v.toBool();
        break;
    case FieldType::Enum: {
        if (!v.isString())
            throw DocumentError(path, QStringLiteral("must be a string, not %1").arg(jsonTypeName(v)));
        const QString s = v.toString();
        QStringList known;
        for (const EnumOption& o : f.options()) {
            if (s == QLatin1String(o.json))
                return static_cast<std::int64_t>(o.value);
            known << QStringLiteral("\"%1\"").arg(QLatin1String(o.json));
        }
        throw DocumentError(path, QStringLiteral("unknown value \"%1\" (expected one of %2)")
                                      .arg(s.left(40), known.join(QStringLiteral(", "))));
    }
    case FieldType::Color:
    case FieldType::Vec2:
    case FieldType::Vec3: {
        const int n = components(f.type);
        if (!v.isArray())
            throw DocumentError(path, QStringLiteral("must be an array of %1 numbers, not %2").arg(n).arg(jsonTypeName(v)));
        const QJsonArray a = v.toArray();
        if (a.size() != n)
            throw DocumentError(path, QStringLiteral("must have %1 components (got %2)").arg(n).arg(a.size()));
        Components c{};
        for (int i = 0; i < n; ++i) {
            if (!a[i].isDouble())
                throw DocumentError(pathAt(path, i), QStringLiteral("must be a number, not %1").arg(jsonTypeName(a[i])));
            c[static_cast<std::size_t>(i)] = a[i].toDouble();
        }
        out = c;
        break;
    }
    case FieldType::Text:
        if (!v.isString())
            throw DocumentError(path, QStringLiteral("must be a string, not %1").arg(jsonTypeName(v)));
        if (v.toString().size() > kMaxStringLength)
            throw DocumentError(path, QStringLiteral("is too long (%1 characters > %2)").arg(v.toString().size()).arg(kMaxStringLength));
        out = v.toString();
        break;
    case FieldType::Curve: {
        if (!v.isArray())
            throw DocumentError(path, QStringLiteral("must be an array of numbers, not %1").arg(jsonTypeName(v)));
        const QJsonArray a = v.toArray();
        if (a.size() > kMaxCurveSamples)
            throw DocumentError(path, QStringLiteral("has too many elements (%1 > %2)").arg(a.size()).arg(kMaxCurveSamples));
        std::vector<double> samples;
        for (qsizetype i = 0; i < a.size(); ++i) {
            if (!a[i].isDouble())
                throw DocumentError(pathAt(path, i), QStringLiteral("must be a number, not %1").arg(jsonTypeName(a[i])));
            samples.push_back(a[i].toDouble());
        }
        out = std::move(samples);
        break;
    }
    case FieldType::Custom:
        throw DocumentError(path, QStringLiteral("is read by its own reader"));
    }
    checkFieldValue(out, f, path, context);
    return out;
}

FieldValue toFieldKind(FieldValue value, const FieldInfo& f, const QString& path)
{
    switch (f.type) {
    case FieldType::Real:
    case FieldType::Frames:
        if (const auto* whole = std::get_if<std::int64_t>(&value))
            return static_cast<double>(*whole);
        return value;
    case FieldType::Integer:
    case FieldType::Enum:
    case FieldType::ShapeRef:
    case FieldType::SourceRef:
        if (const auto* d = std::get_if<double>(&value)) {
            if (!std::isfinite(*d))
                throw DocumentError(path, QStringLiteral("must be a finite number"));
            if (*d != std::floor(*d) || std::abs(*d) > kMaxExactInteger)
                throw DocumentError(path, QStringLiteral("must be an integer (got %1)").arg(num(*d)));
            return static_cast<std::int64_t>(*d);
        }
        return value;
    default:
        return value;
    }
}

void checkFieldValue(const FieldValue& value, const FieldInfo& f, const QString& path, const FieldContext& context)
{
    if (std::holds_alternative<std::monostate>(value)) {
        if (!f.optional)
            throw DocumentError(path, QStringLiteral("is missing"));
        return;
    }
    switch (f.type) {
    case FieldType::Real:
        if (!std::holds_alternative<double>(value))
            throw DocumentError(path, wrongKind(f));
        checkNumber(std::get<double>(value), f, path);
        return;
    case FieldType::Frames:
        if (!std::holds_alternative<double>(value))
            throw DocumentError(path, wrongKind(f));
        checkFrame(std::get<double>(value), path, context.substeps);
        return;
    case FieldType::Integer:
    case FieldType::ShapeRef:
    case FieldType::SourceRef:
        if (!std::holds_alternative<std::int64_t>(value))
            throw DocumentError(path, wrongKind(f));
        checkWhole(std::get<std::int64_t>(value), f, path);
        return;
    case FieldType::Enum:
        if (!std::holds_alternative<std::int64_t>(value)
            || !findOption(f, static_cast<int>(std::get<std::int64_t>(value))))
            throw DocumentError(path, QStringLiteral("is not one of the field's values"));
        return;
    case FieldType::Bool:
        if (!std::holds_alternative<bool>(value))
            throw DocumentError(path, wrongKind(f));
        return;
    case FieldType::Text:
        if (!std::holds_alternative<QString>(value))
            throw DocumentError(path, wrongKind(f));
        if (std::get<QString>(value).size() > kMaxStringLength)
            throw DocumentError(path, QStringLiteral("is too long (> %1 characters)").arg(kMaxStringLength));
        return;
    case FieldType::Color:
    case FieldType::Vec2:
    case FieldType::Vec3: {
        if (!std::holds_alternative<Components>(value))
            throw DocumentError(path, wrongKind(f));
        const Components& c = std::get<Components>(value);
        for (int i = 0; i < components(f.type); ++i)
            checkNumber(c[static_cast<std::size_t>(i)], f, pathAt(path, i));
        return;
    }
    case FieldType::Curve: {
        if (!std::holds_alternative<std::vector<double>>(value))
            throw DocumentError(path, wrongKind(f));
        const auto& samples = std::get<std::vector<double>>(value);
        if (static_cast<qsizetype>(samples.size()) > kMaxCurveSamples)
            throw DocumentError(path, QStringLiteral("has too many samples (%1 > %2)").arg(samples.size()).arg(kMaxCurveSamples));
        for (std::size_t i = 0; i < samples.size(); ++i)
            checkNumber(samples[i], f, pathAt(path, static_cast<qsizetype>(i)));
        return;
    }
    case FieldType::Custom:
        return;
    }
}

QJsonValue writeFieldValue(const FieldValue& value, const FieldInfo& f)
{
    if (std::holds_alternative<std::monostate>(value))
        return QJsonValue::Undefined;
    switch (f.type) {
    case FieldType::Real:
    case FieldType::Frames:
        return std::get<double>(value);
    case FieldType::Integer:
    case FieldType::ShapeRef:
    case FieldType::SourceRef:
        return static_cast<double>(std::get<std::int64_t>(value));
    case FieldType::Bool:
        return std::get<bool>(value);
    case FieldType::Enum: {
        const EnumOption* o = findOption(f, static_cast<int>(std::get<std::int64_t>(value)));
        return o ? QJsonValue(QLatin1String(o->json)) : QJsonValue(QJsonValue::Undefined);
    }
    case FieldType::Text:
        return std::get<QString>(value);
    case FieldType::Color:
    case FieldType::Vec2:
    case FieldType::Vec3: {
        QJsonArray a;
        const Components& c = std::get<Components>(value);
        for (int i = 0; i < components(f.type); ++i)
            a.append(c[static_cast<std::size_t>(i)]);
        return a;
    }
    case FieldType::Curve: {
        QJsonArray a;
        for (double s : std::get<std::vector<double>>(value))
            a.append(s);
        return a;
    }
    case FieldType::Custom:
        break;
    }
    return QJsonValue::Undefined;
}

namespace field_json {

QJsonValue valueAt(const QJsonObject& json, const QStringList& keys, const QString& path, QString& leafPath)
{
    QJsonObject o = json;
    leafPath = path;
    for (qsizetype i = 0; i + 1 < keys.size(); ++i) {
        leafPath = doc::pathOf(leafPath, keys[i]);
        const QJsonValue child = o.value(keys[i]);
        if (child.isUndefined()) {
            for (qsizetype j = i + 1; j < keys.size(); ++j)
                leafPath = doc::pathOf(leafPath, keys[j]);
            return QJsonValue::Undefined;
        }
        if (!child.isObject())
            throw DocumentError(leafPath, QStringLiteral("must be an object, not %1").arg(jsonTypeName(child)));
        o = child.toObject();
    }
    leafPath = doc::pathOf(leafPath, keys.back());
    return o.value(keys.back());
}

void insertAt(QJsonObject& json, const QStringList& keys, const QJsonValue& value)
{
    if (keys.size() == 1) {
        json.insert(keys.front(), value);
        return;
    }
    QJsonObject child = json.value(keys.front()).toObject();
    insertAt(child, keys.mid(1), value);
    json.insert(keys.front(), child);
}

void refuseUnknown(const QJsonObject& json, const QString& path, const QString& prefix, const QSet<QString>& used,
                   const QSet<QString>& known)
{
    for (auto it = json.begin(); it != json.end(); ++it) {
        const QString key = prefix.isEmpty() ? it.key() : prefix + QLatin1Char('.') + it.key();
        if (used.contains(key))
            continue;
        const QString group = key + QLatin1Char('.');
        const bool isGroup = std::any_of(known.begin(), known.end(), [&](const QString& k) { return k.startsWith(group); });
        if (isGroup && it->isObject()) {
            refuseUnknown(it->toObject(), path, key, used, known);
            continue;
        }
        throw DocumentError(doc::pathOf(path, key), isGroup ? QStringLiteral("must be an object, not %1").arg(jsonTypeName(*it))
                                                             : QStringLiteral("unknown field"));
    }
}

} // namespace field_json

} // namespace ks::doc
