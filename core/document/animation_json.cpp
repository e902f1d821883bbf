#include "document/animation_json.h"

#include "document/fields/field_json.h"
#include "document/json_reading.h"
#include "document/scene_enums.h"

#include "audio/audio_analysis.h"

#include <QJsonArray>

#include <algorithm>
#include <cmath>
#include <limits>

namespace ks::doc {

namespace {

const char* interpolationName(sim::Interpolation i)
{
    for (const auto& [name, value] : interpolationNames())
        if (value == i)
            return name;
    return interpolationNames()[1].first; // linear
}

QString keyPath(const QString& path, qsizetype i)
{
    return pathAt(pathOf(path, QStringLiteral("keys")), i);
}

double number(const QJsonValue& v, const QString& path)
{
    if (!v.isDouble())
        throw DocumentError(path, QStringLiteral("must be a number, not %1").arg(jsonTypeName(v)));
    const double d = v.toDouble();
    if (!std::isfinite(d))
        throw DocumentError(path, QStringLiteral("must be a finite number"));
    return d;
}

sim::AnimationValue readValue(const QJsonValue& v, int n, const QString& path)
{
    sim::AnimationValue out{};
    if (n == 1) {
        out[0] = number(v, path);
        return out;
    }
    if (!v.isArray())
        throw DocumentError(path, QStringLiteral("must be an array of %1 numbers, not %2").arg(n).arg(jsonTypeName(v)));
    const QJsonArray a = v.toArray();
    if (a.size() != n)
        throw DocumentError(path, QStringLiteral("must have %1 components (got %2)").arg(n).arg(a.size()));
    for (int i = 0; i < n; ++i)
        out[static_cast<std::size_t>(i)] = number(a[i], pathAt(path, i));
    return out;
}

sim::AnimationHandle readHandle(const QJsonValue& v, int n, const QString& path)
{
    if (!v.isArray())
        throw DocumentError(path, QStringLiteral("must be [frames, value offsets...], not %1").arg(jsonTypeName(v)));
    const QJsonArray a = v.toArray();
    if (a.size() != n + 1)
        throw DocumentError(path, QStringLiteral("must have %1 numbers: a frame offset and %2 value offset%3 (got %4)")
                                      .arg(n + 1)
                                      .arg(n)
                                      .arg(n == 1 ? QString() : QStringLiteral("s"))
                                      .arg(a.size()));
    sim::AnimationHandle h;
    h.time = number(a[0], pathAt(path, 0));
    for (int i = 0; i < n; ++i)
        h.value[static_cast<std::size_t>(i)] = number(a[i + 1], pathAt(path, i + 1));
    return h;
}

QJsonValue writeValue(const sim::AnimationValue& v, int n)
{
    if (n == 1)
        return v[0];
    QJsonArray a;
    for (int i = 0; i < n; ++i)
        a.append(v[static_cast<std::size_t>(i)]);
    return a;
}

QJsonArray writeHandle(const sim::AnimationHandle& h, int n)
{
    QJsonArray a;
    a.append(h.time);
    for (int i = 0; i < n; ++i)
        a.append(h.value[static_cast<std::size_t>(i)]);
    return a;
}

/// An audio driver (issue 28): { "audio": signal, "min": a, "max": b, "attack": s, "release": s },
/// `min` and `max` numbers on a number field, arrays of the field's components on a vector or
/// colour field (there both are required).
sim::Animation readDriver(const QJsonObject& json, const FieldInfo& field, int n, const QString& path)
{
    for (auto it = json.begin(); it != json.end(); ++it)
        if (it.key() != QLatin1String("audio") && it.key() != QLatin1String("min") && it.key() != QLatin1String("max")
            && it.key() != QLatin1String("attack") && it.key() != QLatin1String("release"))
            throw DocumentError(pathOf(path, it.key()), QStringLiteral("unknown field"));
    const QJsonValue signal = json.value(QStringLiteral("audio"));
    const QString signalPath = pathOf(path, QStringLiteral("audio"));
    if (!signal.isString())
        throw DocumentError(signalPath, QStringLiteral("must be a signal name, not %1").arg(jsonTypeName(signal)));
    if (!audio::audioSignalFromName(signal.toString().toStdString())) {
        QStringList names;
        for (int i = 0; i < audio::kAudioSignalCount; ++i)
            names << QLatin1String(audio::audioSignalName(static_cast<audio::AudioSignal>(i)));
        throw DocumentError(signalPath, QStringLiteral("unknown signal '%1' (expected %2)").arg(signal.toString(), names.join(QStringLiteral(", "))));
    }
    sim::AudioDriver d;
    d.signal = signal.toString().toStdString();
    auto optionalNumber = [&](const char* key, double fallback) {
        const QJsonValue v = json.value(QLatin1String(key));
        return v.isUndefined() ? fallback : number(v, pathOf(path, QLatin1String(key)));
    };
    // The components beyond the field's keep sim::AudioDriver's defaults, so a driver made in
    // memory reads back equal.
    auto bound = [&](const char* key, sim::DriverValue out, double fallback) {
        const QString at = pathOf(path, QLatin1String(key));
        const QJsonValue v = json.value(QLatin1String(key));
        if (n == 1) {
            out[0] = optionalNumber(key, fallback);
            return out;
        }
        if (v.isUndefined())
            throw DocumentError(at, QStringLiteral("is missing (a driver of %1 components needs min and max)").arg(n));
        const sim::AnimationValue read = readValue(v, n, at);
        std::copy_n(read.begin(), n, out.begin());
        return out;
    };
    d.min = bound("min", d.min, field.lo > 0.0 ? field.lo : 0.0);
    d.max = bound("max", d.max, 1.0);
    d.attack = optionalNumber("attack", 0.0);
    d.release = optionalNumber("release", 0.0);
    sim::Animation out;
    out.components = n;
    out.audio = d;
    sim::AnimationKey k;
    k.time = 0.0;
    for (std::size_t c = 0; c < static_cast<std::size_t>(n); ++c)
        k.value[c] = d.min[c];
    out.keys.push_back(k);
    return out;
}

/// A driver's numbers: each component of min and max in the field's range, attack and release in
/// [0, kMaxDriverSeconds].
void checkDriver(const sim::AudioDriver& d, const FieldInfo& field, int n, const QString& path)
{
    for (const auto& [key, value] : {std::pair{"min", d.min}, std::pair{"max", d.max}})
        for (int c = 0; c < n; ++c) {
            const double v = value[static_cast<std::size_t>(c)];
            const bool below = field.loOpen ? !(v > field.lo) : v < field.lo;
            const bool above = field.hiOpen ? !(v < field.hi) : v > field.hi;
            if (!std::isfinite(v) || below || above) {
                const QString at = pathOf(path, QLatin1String(key));
                throw DocumentError(n == 1 ? at : pathAt(at, c),
                                    QStringLiteral("must be in %1 (is %2)").arg(rangeText(field), QString::number(v, 'g', 10)));
            }
        }
    for (const auto& [key, v] : {std::pair{"attack", d.attack}, std::pair{"release", d.release}})
        if (!(v >= 0.0 && v <= kMaxDriverSeconds))
            throw DocumentError(pathOf(path, QLatin1String(key)),
                                QStringLiteral("must be in [0, %1] seconds (is %2)").arg(kMaxDriverSeconds).arg(v));
    if (!audio::audioSignalFromName(d.signal))
        throw DocumentError(pathOf(path, QStringLiteral("audio")), QStringLiteral("unknown signal '%1'").arg(QString::fromStdString(d.signal)));
}

} // namespace

int animationComponents(const FieldInfo& field)
{
    switch (field.type) {
    case FieldType::Real: return 1;
    case FieldType::Vec2: return 2;
    case FieldType::Vec3: return 3;
    case FieldType::Color: return 4;
    default: return 0;
    }
}

bool isAnimationJson(const QJsonValue& json)
{
    return json.isObject();
}

sim::Animation readAnimation(const QJsonValue& json, const FieldInfo& field, const QString& path)
{
    const int n = animationComponents(field);
    if (n == 0)
        throw DocumentError(path, QStringLiteral("cannot be animated"));
    if (!json.isObject())
        throw DocumentError(path, QStringLiteral("must be an animation object ({\"keys\": [...]}), not %1").arg(jsonTypeName(json)));
    if (json.toObject().contains(QStringLiteral("audio"))) {
        sim::Animation driven = readDriver(json.toObject(), field, n, path);
        checkAnimation(driven, field, path);
        return driven;
    }
    ObjectReader object(json.toObject(), path);
    const QJsonArray keys = object.array(QStringLiteral("keys"), kMaxAnimationKeys);
    object.finish();
    if (keys.isEmpty())
        throw DocumentError(pathOf(path, QStringLiteral("keys")), QStringLiteral("needs at least one key"));
    sim::Animation out;
    out.components = n;
    for (qsizetype i = 0; i < keys.size(); ++i) {
        const QString kp = keyPath(path, i);
        if (!keys[i].isObject())
            throw DocumentError(kp, QStringLiteral("must be an object, not %1").arg(jsonTypeName(keys[i])));
        const QJsonObject keyJson = keys[i].toObject();
        for (auto it = keyJson.begin(); it != keyJson.end(); ++it)
            if (it.key() != QLatin1String("frame") && it.key() != QLatin1String("value") && it.key() != QLatin1String("in")
                && it.key() != QLatin1String("out") && it.key() != QLatin1String("interpolation"))
                throw DocumentError(pathOf(kp, it.key()), QStringLiteral("unknown field"));
        ObjectReader key(keyJson, kp);
        sim::AnimationKey k;
        if (!key.has(QStringLiteral("frame")))
            throw DocumentError(key.pathOf(QStringLiteral("frame")), QStringLiteral("is missing"));
        k.time = number(key.json().value(QStringLiteral("frame")), key.pathOf(QStringLiteral("frame")));
        if (std::abs(k.time) > static_cast<double>(kMaxFrames))
            throw DocumentError(key.pathOf(QStringLiteral("frame")), QStringLiteral("must be in [-%1, %1]").arg(kMaxFrames));
        if (!key.has(QStringLiteral("value")))
            throw DocumentError(key.pathOf(QStringLiteral("value")), QStringLiteral("is missing"));
        k.value = readValue(key.json().value(QStringLiteral("value")), n, key.pathOf(QStringLiteral("value")));
        k.interpolation = key.enumeration<sim::Interpolation>(QStringLiteral("interpolation"), interpolationNames(),
                                                              sim::Interpolation::Linear);
        if (key.has(QStringLiteral("in")))
            k.in = readHandle(key.json().value(QStringLiteral("in")), n, key.pathOf(QStringLiteral("in")));
        if (key.has(QStringLiteral("out")))
            k.out = readHandle(key.json().value(QStringLiteral("out")), n, key.pathOf(QStringLiteral("out")));
        out.keys.push_back(k);
    }
    checkAnimation(out, field, path);
    return out;
}

void checkAnimation(const sim::Animation& animation, const FieldInfo& field, const QString& path)
{
    const int n = animationComponents(field);
    if (n == 0)
        throw DocumentError(path, QStringLiteral("cannot be animated"));
    if (animation.components != n)
        throw DocumentError(path, QStringLiteral("animation has %1 components, the field %2").arg(animation.components).arg(n));
    if (animation.audio)
        checkDriver(*animation.audio, field, n, path);
    if (static_cast<qsizetype>(animation.keys.size()) > kMaxAnimationKeys)
        throw DocumentError(pathOf(path, QStringLiteral("keys")), QStringLiteral("has too many keys (> %1)").arg(kMaxAnimationKeys));
    // Structure first (finite, increasing frames, handle directions), then each value against the
    // field's range in the words the plain field uses.
    const double inf = std::numeric_limits<double>::infinity();
    if (const auto problem = animation.validate(-inf, inf)) {
        QString where = pathOf(path, QStringLiteral("keys"));
        if (problem->key >= 0) {
            where = pathAt(where, problem->key);
            if (!problem->field.empty())
                where = pathOf(where, QString::fromStdString(problem->field));
        }
        throw DocumentError(where, QString::fromStdString(problem->message));
    }
    for (std::size_t i = 0; i < animation.keys.size(); ++i)
        for (int c = 0; c < n; ++c) {
            const double v = animation.keys[i].value[static_cast<std::size_t>(c)];
            const bool below = field.loOpen ? !(v > field.lo) : v < field.lo;
            const bool above = field.hiOpen ? !(v < field.hi) : v > field.hi;
            if (below || above) {
                QString where = pathOf(pathAt(pathOf(path, QStringLiteral("keys")), static_cast<qsizetype>(i)), QStringLiteral("value"));
                if (n > 1)
                    where = pathAt(where, c);
                throw DocumentError(where, QStringLiteral("must be in %1 (is %2)").arg(rangeText(field), QString::number(v, 'g', 10)));
            }
        }
    // Between the keys: a Bézier segment whose handles overshoot out of the field's range is
    // refused (not clamped), named by the handle that leaves the key.
    for (std::size_t i = 0; i + 1 < animation.keys.size(); ++i)
        for (int c = 0; c < n; ++c) {
            const auto [lo, hi] = animation.segmentRange(i, c);
            const bool below = field.loOpen ? !(lo > field.lo) : lo < field.lo;
            const bool above = field.hiOpen ? !(hi < field.hi) : hi > field.hi;
            if (below || above) {
                QString where = pathOf(pathAt(pathOf(path, QStringLiteral("keys")), static_cast<qsizetype>(i)), QStringLiteral("out"));
                throw DocumentError(where, QStringLiteral("the curve to the next key (frame %1) leaves %2 (reaches %3%4): "
                                                          "shorten or flatten the handles")
                                               .arg(QString::number(animation.keys[i + 1].time, 'g', 10), rangeText(field),
                                                    QString::number(below ? lo : hi, 'g', 6),
                                                    n > 1 ? QStringLiteral(" in component %1").arg(c) : QString()));
            }
        }
}

QJsonObject writeAnimation(const sim::Animation& animation)
{
    if (animation.audio) {
        const sim::AudioDriver& d = *animation.audio;
        QJsonObject out;
        out.insert(QStringLiteral("audio"), QString::fromStdString(d.signal));
        out.insert(QStringLiteral("min"), writeValue(d.min, animation.components));
        out.insert(QStringLiteral("max"), writeValue(d.max, animation.components));
        if (d.attack != 0.0)
            out.insert(QStringLiteral("attack"), d.attack);
        if (d.release != 0.0)
            out.insert(QStringLiteral("release"), d.release);
        return out;
    }
    const int n = animation.components;
    QJsonArray keys;
    static const sim::AnimationHandle kZero{};
    for (const sim::AnimationKey& k : animation.keys) {
        QJsonObject key;
        key.insert(QStringLiteral("frame"), k.time);
        key.insert(QStringLiteral("value"), writeValue(k.value, n));
        if (k.interpolation != sim::Interpolation::Linear)
            key.insert(QStringLiteral("interpolation"), QLatin1String(interpolationName(k.interpolation)));
        const bool bezier = k.interpolation == sim::Interpolation::Bezier;
        if (bezier || !(k.in == kZero))
            key.insert(QStringLiteral("in"), writeHandle(k.in, n));
        if (bezier || !(k.out == kZero))
            key.insert(QStringLiteral("out"), writeHandle(k.out, n));
        keys.append(key);
    }
    QJsonObject out;
    out.insert(QStringLiteral("keys"), keys);
    return out;
}

FieldValue fieldValueOf(const sim::AnimationValue& value, const FieldInfo& field)
{
    if (animationComponents(field) == 1)
        return value[0];
    return Components{value[0], value[1], value[2], value[3]};
}

sim::AnimationValue animationValue(const FieldValue& value)
{
    if (const auto* d = std::get_if<double>(&value))
        return {*d, 0.0, 0.0, 0.0};
    if (const auto* c = std::get_if<Components>(&value))
        return {(*c)[0], (*c)[1], (*c)[2], (*c)[3]};
    return {};
}

} // namespace ks::doc
