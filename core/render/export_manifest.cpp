#include "render/export_manifest.h"

#include "render/atomic_file.h"

#include <QCryptographicHash>
#include <QJsonArray>
#include <QJsonDocument>

namespace ks::render {

namespace {

// Frame numbers and counts travel as JSON doubles: exact up to 2^53, far above any real export.
QJsonValue integer(std::int64_t v)
{
    return QJsonValue(static_cast<double>(v));
}

bool readInteger(const QJsonObject& json, const char* key, const QString& where, std::int64_t& out,
                 QString* error)
{
    const QJsonValue v = json.value(QLatin1String(key));
    const double d = v.toDouble(-1.5);
    if (!v.isDouble() || d != static_cast<double>(static_cast<std::int64_t>(d))) {
        if (error)
            *error = QStringLiteral("%1%2: must be an integer").arg(where, QLatin1String(key));
        return false;
    }
    out = static_cast<std::int64_t>(d);
    return true;
}

} // namespace

QJsonObject ExportManifest::toJson() const
{
    QJsonObject json;
    json["format"] = "keyswarm-export";
    json["version"] = kVersion;
    json["generator"] = generator;
    json["scene"] = scene;
    json["sceneHash"] = sceneHash;
    json["fps"] = fps;
    json["width"] = width;
    json["height"] = height;
    json["firstFrame"] = integer(firstFrame);
    json["lastFrame"] = integer(lastFrame);
    json["particleCount"] = integer(static_cast<std::int64_t>(particleCount));
    QJsonArray frameArray;
    for (const ManifestFrame& f : frames) {
        QJsonObject o;
        o["frame"] = integer(f.frame);
        if (!f.png.isEmpty())
            o["png"] = f.png;
        if (!f.ply.isEmpty())
            o["ply"] = f.ply;
        if (!f.csv.isEmpty())
            o["csv"] = f.csv;
        o["particleCount"] = integer(static_cast<std::int64_t>(f.particleCount));
        frameArray.append(o);
    }
    json["frames"] = frameArray;
    QJsonArray keyArray;
    for (const ManifestKeyframe& k : keyframes) {
        QJsonObject o;
        o["id"] = k.id;
        o["name"] = k.name;
        o["kind"] = k.kind;
        o["activationFrame"] = integer(k.activationFrame);
        o["arrivalFrame"] = integer(k.arrivalFrame);
        keyArray.append(o);
    }
    json["keyframes"] = keyArray;
    if (!video.isEmpty())
        json["video"] = video;
    json["complete"] = complete;
    if (stoppedAtFrame) {
        json["stoppedAtFrame"] = integer(*stoppedAtFrame);
        json["stopReason"] = stopReason;
    }
    return json;
}

std::optional<ExportManifest> ExportManifest::fromJson(const QJsonObject& json, QString* error)
{
    auto fail = [error](const QString& message) -> std::optional<ExportManifest> {
        if (error)
            *error = message;
        return std::nullopt;
    };
    if (json.value("format").toString() != QLatin1String("keyswarm-export"))
        return fail(QStringLiteral("format: expected \"keyswarm-export\""));
    if (json.value("version").toInt(-1) != kVersion)
        return fail(QStringLiteral("version: expected %1").arg(kVersion));
    ExportManifest m;
    m.generator = json.value("generator").toString();
    m.scene = json.value("scene").toString();
    m.sceneHash = json.value("sceneHash").toString();
    std::int64_t v = 0;
    const QString top;
    for (auto [key, target] : {std::pair<const char*, int*>{"fps", &m.fps}, {"width", &m.width},
                               {"height", &m.height}}) {
        if (!readInteger(json, key, top, v, error))
            return std::nullopt;
        *target = static_cast<int>(v);
    }
    if (!readInteger(json, "firstFrame", top, m.firstFrame, error) ||
        !readInteger(json, "lastFrame", top, m.lastFrame, error) ||
        !readInteger(json, "particleCount", top, v, error))
        return std::nullopt;
    m.particleCount = static_cast<std::uint64_t>(v);
    const QJsonArray frameArray = json.value("frames").toArray();
    for (qsizetype i = 0; i < frameArray.size(); ++i) {
        const QJsonObject o = frameArray[i].toObject();
        const QString where = QStringLiteral("frames[%1].").arg(i);
        ManifestFrame f;
        if (!readInteger(o, "frame", where, f.frame, error) ||
            !readInteger(o, "particleCount", where, v, error))
            return std::nullopt;
        f.particleCount = static_cast<std::uint64_t>(v);
        f.png = o.value("png").toString();
        f.ply = o.value("ply").toString();
        f.csv = o.value("csv").toString();
        m.frames.push_back(f);
    }
    const QJsonArray keyArray = json.value("keyframes").toArray();
    for (qsizetype i = 0; i < keyArray.size(); ++i) {
        const QJsonObject o = keyArray[i].toObject();
        const QString where = QStringLiteral("keyframes[%1].").arg(i);
        ManifestKeyframe k;
        k.id = o.value("id").toString();
        k.name = o.value("name").toString();
        k.kind = o.value("kind").toString();
        if (!readInteger(o, "activationFrame", where, k.activationFrame, error) ||
            !readInteger(o, "arrivalFrame", where, k.arrivalFrame, error))
            return std::nullopt;
        m.keyframes.push_back(k);
    }
    m.video = json.value("video").toString();
    m.complete = json.value("complete").toBool();
    if (json.contains("stoppedAtFrame")) {
        std::int64_t stopped = 0;
        if (!readInteger(json, "stoppedAtFrame", top, stopped, error))
            return std::nullopt;
        m.stoppedAtFrame = stopped;
        m.stopReason = json.value("stopReason").toString();
    }
    return m;
}

bool ExportManifest::write(const QString& path, QString* error) const
{
    return writeFileAtomically(path, QJsonDocument(toJson()).toJson(QJsonDocument::Indented), error);
}

QString ExportManifest::hashScene(const QByteArray& sceneBytes)
{
    return QStringLiteral("sha256:") +
           QString::fromLatin1(QCryptographicHash::hash(sceneBytes, QCryptographicHash::Sha256).toHex());
}

} // namespace ks::render
