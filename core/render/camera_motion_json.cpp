#include "render/camera_motion_json.h"

#include <QJsonArray>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

namespace ks::render {

namespace {

struct Member
{
    const char* key;
    std::optional<sim::Animation> CameraMotion::*animation;
    int components;
};

constexpr std::array<Member, 5> kMembers{{{"position", &CameraMotion::position, 3},
                                          {"target", &CameraMotion::target, 3},
                                          {"up", &CameraMotion::up, 3},
                                          {"fov", &CameraMotion::fov, 1},
                                          {"orthoHeight", &CameraMotion::orthoHeight, 1}}};

constexpr std::array<std::pair<sim::Interpolation, const char*>, 3> kInterpolations{
    {{sim::Interpolation::Constant, "constant"},
     {sim::Interpolation::Linear, "linear"},
     {sim::Interpolation::Bezier, "bezier"}}};

QJsonArray valuesJson(double first, const sim::AnimationValue& v, int components, bool withFirst)
{
    QJsonArray a;
    if (withFirst)
        a.append(first);
    for (int c = 0; c < components; ++c)
        a.append(v[static_cast<std::size_t>(c)]);
    return a;
}

/// `n` finite numbers in `json` into out[0..n).
bool readNumbers(const QJsonValue& json, int n, double* out)
{
    const QJsonArray a = json.toArray();
    if (!json.isArray() || a.size() != n)
        return false;
    for (int i = 0; i < n; ++i) {
        if (!a[i].isDouble() || !std::isfinite(a[i].toDouble()))
            return false;
        out[i] = a[i].toDouble();
    }
    return true;
}

bool readKey(const QJsonObject& o, int components, sim::AnimationKey& k, QString& problem)
{
    if (!o.value(QLatin1String("frame")).isDouble() ||
        !std::isfinite(o.value(QLatin1String("frame")).toDouble())) {
        problem = QStringLiteral("frame: must be a number");
        return false;
    }
    k.time = o.value(QLatin1String("frame")).toDouble();
    if (!readNumbers(o.value(QLatin1String("value")), components, k.value.data())) {
        problem = QStringLiteral("value: must be %1 numbers").arg(components);
        return false;
    }
    const QString name = o.value(QLatin1String("interpolation")).toString();
    bool known = false;
    for (const auto& [interpolation, text] : kInterpolations)
        if (name == QLatin1String(text)) {
            k.interpolation = interpolation;
            known = true;
        }
    if (!known) {
        problem = QStringLiteral("interpolation: must be constant, linear or bezier");
        return false;
    }
    for (const auto& [key, handle] : {std::pair{"in", &k.in}, std::pair{"out", &k.out}}) {
        double numbers[5] = {};
        if (!readNumbers(o.value(QLatin1String(key)), components + 1, numbers)) {
            problem = QStringLiteral("%1: must be %2 numbers").arg(QLatin1String(key)).arg(components + 1);
            return false;
        }
        handle->time = numbers[0];
        for (int c = 0; c < components; ++c)
            handle->value[static_cast<std::size_t>(c)] = numbers[c + 1];
    }
    return true;
}

} // namespace

QJsonObject cameraMotionToJson(const CameraMotion& motion)
{
    QJsonObject json;
    for (const Member& m : kMembers) {
        const std::optional<sim::Animation>& a = motion.*m.animation;
        if (!a)
            continue;
        QJsonArray keys;
        for (const sim::AnimationKey& k : a->keys) {
            QJsonObject o;
            o[QLatin1String("frame")] = k.time;
            o[QLatin1String("value")] = valuesJson(0.0, k.value, m.components, false);
            for (const auto& [interpolation, text] : kInterpolations)
                if (k.interpolation == interpolation)
                    o[QLatin1String("interpolation")] = QLatin1String(text);
            o[QLatin1String("in")] = valuesJson(k.in.time, k.in.value, m.components, true);
            o[QLatin1String("out")] = valuesJson(k.out.time, k.out.value, m.components, true);
            keys.append(o);
        }
        json[QLatin1String(m.key)] = QJsonObject{{QLatin1String("keys"), keys}};
    }
    return json;
}

bool cameraMotionFromJson(const QJsonObject& json, const QString& where, CameraMotion& motion, QString* error)
{
    motion = {};
    for (auto it = json.begin(); it != json.end(); ++it) {
        const Member* member = nullptr;
        for (const Member& m : kMembers)
            if (it.key() == QLatin1String(m.key))
                member = &m;
        const QString at = where + it.key();
        auto fail = [&](const QString& message) {
            if (error)
                *error = at + QStringLiteral(": ") + message;
            return false;
        };
        if (!member)
            return fail(QStringLiteral("is not a camera field"));
        const QJsonValue keys = it.value().toObject().value(QLatin1String("keys"));
        if (!keys.isArray() || keys.toArray().isEmpty())
            return fail(QStringLiteral("must be {\"keys\": [...]} with at least one key"));
        sim::Animation a;
        a.components = member->components;
        const QJsonArray list = keys.toArray();
        for (qsizetype i = 0; i < list.size(); ++i) {
            sim::AnimationKey k;
            QString problem;
            if (!readKey(list[i].toObject(), member->components, k, problem)) {
                if (error)
                    *error = QStringLiteral("%1.keys[%2].%3").arg(at).arg(i).arg(problem);
                return false;
            }
            a.keys.push_back(k);
        }
        const double inf = std::numeric_limits<double>::infinity();
        if (const auto problem = a.validate(-inf, inf)) {
            if (error)
                *error = QStringLiteral("%1.keys[%2].%3: %4")
                             .arg(at)
                             .arg(problem->key)
                             .arg(QString::fromStdString(problem->field),
                                  QString::fromStdString(problem->message));
            return false;
        }
        motion.*member->animation = std::move(a);
    }
    return true;
}

} // namespace ks::render
