#include "document/json_reading.h"

#include "document/limits.h"
#include "document/scene_enums.h"

#include <cmath>

namespace ks::doc {

namespace {

// Integers in JSON are doubles: beyond 2^53 they are no longer exact.
constexpr double kMaxExactInteger = 9007199254740992.0;

} // namespace

QString jsonTypeName(const QJsonValue& v)
{
    switch (v.type()) {
    case QJsonValue::Null: return QStringLiteral("null");
    case QJsonValue::Bool: return QStringLiteral("a boolean");
    case QJsonValue::Double: return QStringLiteral("a number");
    case QJsonValue::String: return QStringLiteral("a string");
    case QJsonValue::Array: return QStringLiteral("an array");
    case QJsonValue::Object: return QStringLiteral("an object");
    case QJsonValue::Undefined: break;
    }
    return QStringLiteral("missing");
}

namespace {

QString num(double v)
{
    return QString::number(v, 'g', 10);
}

std::int64_t toInteger(const QJsonValue& v, const QString& path, std::int64_t lo, std::int64_t hi)
{
    if (!v.isDouble())
        throw DocumentError(path, QStringLiteral("must be an integer, not %1").arg(jsonTypeName(v)));
    const double d = v.toDouble();
    if (!std::isfinite(d))
        throw DocumentError(path, QStringLiteral("must be a finite number"));
    if (d != std::floor(d))
        throw DocumentError(path, QStringLiteral("must be an integer (got %1)").arg(num(d)));
    if (d < static_cast<double>(lo) || d > static_cast<double>(hi) || std::abs(d) > kMaxExactInteger)
        throw DocumentError(path, QStringLiteral("must be in [%1, %2] (got %3)").arg(lo).arg(hi).arg(num(d)));
    return static_cast<std::int64_t>(d);
}

} // namespace

QString pathAt(const QString& path, qsizetype i)
{
    return path + QLatin1Char('[') + QString::number(i) + QLatin1Char(']');
}

QString pathOf(const QString& path, const QString& key)
{
    return path.isEmpty() ? key : path + QLatin1Char('.') + key;
}

double readReal(const QJsonValue& v, const QString& path, double lo, double hi)
{
    if (!v.isDouble())
        throw DocumentError(path, QStringLiteral("must be a number, not %1").arg(jsonTypeName(v)));
    const double d = v.toDouble();
    if (!std::isfinite(d))
        throw DocumentError(path, QStringLiteral("must be a finite number"));
    if (d < lo || d > hi)
        throw DocumentError(path, QStringLiteral("must be in [%1, %2] (got %3)").arg(num(lo), num(hi), num(d)));
    return d;
}

double checkFrame(double frame, const QString& path, int substeps)
{
    if (!std::isfinite(frame))
        throw DocumentError(path, QStringLiteral("must be a finite number"));
    if (frame < 0.0)
        throw DocumentError(path, QStringLiteral("must be >= 0 (got %1)").arg(num(frame)));
    if (frame > static_cast<double>(kMaxFrames))
        throw DocumentError(path, QStringLiteral("is beyond the limit of %1 frames (got %2)").arg(kMaxFrames).arg(num(frame)));
    const double steps = frame * substeps;
    if (steps != std::round(steps))
        throw DocumentError(path, QStringLiteral("frame %1 is off the step grid (%2 substeps per frame)")
                                      .arg(num(frame)).arg(substeps));
    return frame;
}

namespace {

/// N numbers in [lo, hi] from an array value, or false (without a word) when it is anything else:
/// the fast path of the element readers; the checked path below says what is wrong, and where.
template <int N>
bool tryReals(const QJsonValue& v, double lo, double hi, double* out)
{
    if (!v.isArray())
        return false;
    const QJsonArray a = v.toArray();
    if (a.size() != N)
        return false;
    for (int i = 0; i < N; ++i) {
        const QJsonValue c = a[i];
        if (!c.isDouble())
            return false;
        out[i] = c.toDouble();
        if (!std::isfinite(out[i]) || out[i] < lo || out[i] > hi)
            return false;
    }
    return true;
}

template <int N>
void readReals(const QJsonValue& v, const QString& path, double lo, double hi, const char* shape, double* out)
{
    if (tryReals<N>(v, lo, hi, out))
        return;
    if (!v.isArray())
        throw DocumentError(path, QStringLiteral("must be an array %1, not %2").arg(QLatin1String(shape), jsonTypeName(v)));
    const QJsonArray a = v.toArray();
    if (a.size() != N)
        throw DocumentError(path, QStringLiteral("must have %1 components (got %2)").arg(N).arg(a.size()));
    for (int i = 0; i < N; ++i)
        out[i] = readReal(a[i], pathAt(path, i), lo, hi);
}

constexpr const char* kXyz = "[x, y, z]";
constexpr const char* kRgba = "[r, g, b, a]";
constexpr const char* kXy = "[x, y]";

} // namespace

Eigen::Vector3d readVec3(const QJsonValue& v, const QString& path)
{
    Eigen::Vector3d out;
    readReals<3>(v, path, -kMaxCoordinate, kMaxCoordinate, kXyz, out.data());
    return out;
}

Eigen::Vector4d readColor(const QJsonValue& v, const QString& path)
{
    Eigen::Vector4d out;
    readReals<4>(v, path, 0.0, 1.0, kRgba, out.data());
    return out;
}

geometry::Point readPoint2(const QJsonValue& v, const QString& path)
{
    double c[2];
    readReals<2>(v, path, -kMaxCoordinate, kMaxCoordinate, kXy, c);
    return {c[0], c[1]};
}

Eigen::Vector3d readVec3(const QJsonValue& v, const QString& parent, qsizetype index)
{
    Eigen::Vector3d out;
    return tryReals<3>(v, -kMaxCoordinate, kMaxCoordinate, out.data()) ? out : readVec3(v, pathAt(parent, index));
}

Eigen::Vector4d readColor(const QJsonValue& v, const QString& parent, qsizetype index)
{
    Eigen::Vector4d out;
    return tryReals<4>(v, 0.0, 1.0, out.data()) ? out : readColor(v, pathAt(parent, index));
}

geometry::Point readPoint2(const QJsonValue& v, const QString& parent, qsizetype index)
{
    double c[2];
    return tryReals<2>(v, -kMaxCoordinate, kMaxCoordinate, c) ? geometry::Point{c[0], c[1]}
                                                              : readPoint2(v, pathAt(parent, index));
}

ObjectReader::ObjectReader(QJsonObject object, QString path) : m_object(std::move(object)), m_path(std::move(path)) {}

QJsonValue ObjectReader::value(const QString& key, QJsonValue::Type type, const char* wanted)
{
    m_read.insert(key);
    const QJsonValue v = m_object.value(key);
    if (v.isUndefined())
        throw DocumentError(pathOf(key), QStringLiteral("is missing"));
    if (v.type() != type)
        throw DocumentError(pathOf(key), QStringLiteral("must be %1, not %2").arg(QLatin1String(wanted), jsonTypeName(v)));
    return v;
}

double ObjectReader::real(const QString& key, double lo, double hi)
{
    m_read.insert(key);
    if (!has(key))
        throw DocumentError(pathOf(key), QStringLiteral("is missing"));
    return readReal(m_object.value(key), pathOf(key), lo, hi);
}

double ObjectReader::real(const QString& key, double lo, double hi, double fallback)
{
    return has(key) ? real(key, lo, hi) : fallback;
}

std::int64_t ObjectReader::integer(const QString& key, std::int64_t lo, std::int64_t hi)
{
    m_read.insert(key);
    if (!has(key))
        throw DocumentError(pathOf(key), QStringLiteral("is missing"));
    return toInteger(m_object.value(key), pathOf(key), lo, hi);
}

std::int64_t ObjectReader::integer(const QString& key, std::int64_t lo, std::int64_t hi, std::int64_t fallback)
{
    return has(key) ? integer(key, lo, hi) : fallback;
}

bool ObjectReader::boolean(const QString& key, bool fallback)
{
    if (!has(key)) {
        m_read.insert(key);
        return fallback;
    }
    return value(key, QJsonValue::Bool, "true or false").toBool();
}

QString ObjectReader::string(const QString& key)
{
    const QString s = value(key, QJsonValue::String, "a string").toString();
    if (s.size() > kMaxStringLength)
        throw DocumentError(pathOf(key), QStringLiteral("is too long (%1 characters > %2)").arg(s.size()).arg(kMaxStringLength));
    return s;
}

QString ObjectReader::string(const QString& key, const QString& fallback)
{
    if (!has(key)) {
        m_read.insert(key);
        return fallback;
    }
    return string(key);
}

std::string ObjectReader::name(const QString& key)
{
    return string(key, QString()).toStdString();
}

QByteArray ObjectReader::base64(const QString& key)
{
    const QString s = value(key, QJsonValue::String, "a base64 string").toString();
    // 4 base64 characters carry 3 bytes.
    if (s.size() / 4 * 3 > kMaxEmbeddedBytes)
        throw DocumentError(pathOf(key), QStringLiteral("embedded data is too large (> %1 bytes)").arg(kMaxEmbeddedBytes));
    auto decoded = QByteArray::fromBase64Encoding(s.toLatin1(), QByteArray::AbortOnBase64DecodingErrors);
    if (!decoded)
        throw DocumentError(pathOf(key), QStringLiteral("is not valid base64"));
    if (decoded.decoded.isEmpty())
        throw DocumentError(pathOf(key), QStringLiteral("embedded data is empty"));
    return decoded.decoded;
}

ObjectReader ObjectReader::object(const QString& key)
{
    return ObjectReader(value(key, QJsonValue::Object, "an object").toObject(), pathOf(key));
}

std::optional<ObjectReader> ObjectReader::optionalObject(const QString& key)
{
    if (!has(key)) {
        m_read.insert(key);
        return std::nullopt;
    }
    return object(key);
}

QJsonArray ObjectReader::array(const QString& key, qsizetype maxSize)
{
    const QJsonArray a = value(key, QJsonValue::Array, "an array").toArray();
    if (a.size() > maxSize)
        throw DocumentError(pathOf(key), QStringLiteral("has too many elements (%1 > %2)").arg(a.size()).arg(maxSize));
    return a;
}

std::optional<QJsonArray> ObjectReader::optionalArray(const QString& key, qsizetype maxSize)
{
    if (!has(key)) {
        m_read.insert(key);
        return std::nullopt;
    }
    return array(key, maxSize);
}

Eigen::Vector3d ObjectReader::vec3(const QString& key)
{
    m_read.insert(key);
    if (!has(key))
        throw DocumentError(pathOf(key), QStringLiteral("is missing"));
    return readVec3(m_object.value(key), pathOf(key));
}

Eigen::Vector3d ObjectReader::vec3(const QString& key, const Eigen::Vector3d& fallback)
{
    m_read.insert(key);
    return has(key) ? vec3(key) : fallback;
}

geometry::Point ObjectReader::point2(const QString& key)
{
    m_read.insert(key);
    if (!has(key))
        throw DocumentError(pathOf(key), QStringLiteral("is missing"));
    return readPoint2(m_object.value(key), pathOf(key));
}

geometry::Point ObjectReader::point2(const QString& key, const geometry::Point& fallback)
{
    return has(key) ? point2(key) : fallback;
}

Eigen::Vector4d ObjectReader::color(const QString& key)
{
    m_read.insert(key);
    if (!has(key))
        throw DocumentError(pathOf(key), QStringLiteral("is missing"));
    return readColor(m_object.value(key), pathOf(key));
}

Eigen::Vector4d ObjectReader::color(const QString& key, const Eigen::Vector4d& fallback)
{
    m_read.insert(key);
    return has(key) ? color(key) : fallback;
}

double ObjectReader::frame(const QString& key, int substeps)
{
    m_read.insert(key);
    if (!has(key))
        throw DocumentError(pathOf(key), QStringLiteral("is missing"));
    const QJsonValue v = m_object.value(key);
    if (!v.isDouble())
        throw DocumentError(pathOf(key), QStringLiteral("must be a number of frames, not %1").arg(jsonTypeName(v)));
    return checkFrame(v.toDouble(), pathOf(key), substeps);
}

double ObjectReader::frame(const QString& key, int substeps, double fallback)
{
    m_read.insert(key);
    return has(key) ? frame(key, substeps) : fallback;
}

void ObjectReader::finish() const
{
    for (auto it = m_object.begin(); it != m_object.end(); ++it)
        if (!m_read.contains(it.key()))
            throw DocumentError(pathOf(it.key().left(64)), QStringLiteral("unknown field"));
}

} // namespace ks::doc
