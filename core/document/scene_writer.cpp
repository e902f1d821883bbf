#include "document/scene_writer.h"

#include "document/document_error.h"
#include "document/scene_enums.h"
#include "document/scene_format.h"

#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSaveFile>

namespace ks::doc {

namespace {

QString L(const char* s)
{
    return QString::fromLatin1(s);
}

// Only values that differ from the reader's default are written: compact files, and a canonical
// form (the same model always gives the same bytes).
void putReal(QJsonObject& o, const char* key, double v, double fallback)
{
    if (v != fallback)
        o.insert(L(key), v);
}

void putInt(QJsonObject& o, const char* key, std::int64_t v, std::int64_t fallback)
{
    if (v != fallback)
        o.insert(L(key), static_cast<double>(v));
}

void putBool(QJsonObject& o, const char* key, bool v, bool fallback)
{
    if (v != fallback)
        o.insert(L(key), v);
}

void putString(QJsonObject& o, const char* key, const QString& v)
{
    if (!v.isEmpty())
        o.insert(L(key), v);
}

template <typename Vec>
QJsonArray array(const Vec& v)
{
    QJsonArray a;
    for (Eigen::Index i = 0; i < v.size(); ++i)
        a.append(v[i]);
    return a;
}

template <typename Vec>
void putVec(QJsonObject& o, const char* key, const Vec& v, const Vec& fallback)
{
    if (v != fallback)
        o.insert(L(key), array(v));
}

template <typename Vec>
void putList(QJsonObject& o, const char* key, const std::vector<Vec>& list)
{
    if (list.empty())
        return;
    QJsonArray a;
    for (const auto& v : list)
        a.append(array(v));
    o.insert(L(key), a);
}

template <typename E>
void putEnum(QJsonObject& o, const char* key, EnumNames<E> names, E v, std::optional<E> fallback = std::nullopt)
{
    if (!fallback || v != *fallback)
        o.insert(L(key), enumName(names, v));
}

QJsonArray point2(const geometry::Point& p)
{
    return QJsonArray{p.x(), p.y()};
}

QJsonArray ring(const geometry::Ring& r)
{
    QJsonArray a;
    for (const auto& p : r.points)
        a.append(point2(p));
    return a;
}

QJsonObject assetJson(const Asset& asset)
{
    QJsonObject o;
    putString(o, "file", asset.file);
    if (!asset.data.isEmpty())
        o.insert(L("data"), QString::fromLatin1(asset.data.toBase64()));
    return o;
}

QJsonObject regionJson(const sim::RegionDef& r)
{
    QJsonObject o;
    const sim::RegionDef d;
    o.insert(L("kind"), enumName(regionKindNames(), r.kind));
    if (r.kind != sim::RegionKind::Everywhere)
        o.insert(L("center"), array(r.center));
    if (r.kind == sim::RegionKind::Sphere)
        o.insert(L("radius"), r.radius);
    if (r.kind == sim::RegionKind::Box)
        o.insert(L("halfExtents"), array(r.halfExtents));
    putBool(o, "invert", r.invert, false);
    return o;
}

void putRegion(QJsonObject& o, const char* key, const sim::RegionDef& r)
{
    if (r.kind != sim::RegionKind::Everywhere || r.invert)
        o.insert(L(key), regionJson(r));
}

void putObject(QJsonObject& o, const char* key, const QJsonObject& child)
{
    if (!child.isEmpty())
        o.insert(L(key), child);
}

} // namespace

QJsonObject SceneWriter::settingsJson(const Settings& s)
{
    const Settings d;
    QJsonObject o;
    o.insert(L("fps"), s.fps);
    o.insert(L("substeps"), s.substeps);
    o.insert(L("durationFrames"), static_cast<double>(s.durationFrames));
    putInt(o, "seed", static_cast<std::int64_t>(s.seed), 1);
    putInt(o, "width", s.width, d.width);
    putInt(o, "height", s.height, d.height);
    if (s.background != d.background)
        o.insert(L("background"), QJsonArray{s.background[0], s.background[1], s.background[2], s.background[3]});
    QJsonObject view;
    if (s.viewCenterX != 0.0 || s.viewCenterY != 0.0)
        view.insert(L("center"), QJsonArray{s.viewCenterX, s.viewCenterY});
    putReal(view, "height", s.viewHeight, d.viewHeight);
    putObject(o, "view", view);
    QJsonObject look;
    putEnum(look, "blend", blendNames(), s.blend, std::optional(d.blend));
    putReal(look, "softness", s.softness, d.softness);
    putReal(look, "exposure", s.exposure, d.exposure);
    putReal(look, "sizeMultiplier", s.sizeMultiplier, d.sizeMultiplier);
    putReal(look, "minRadiusPx", s.minRadiusPx, d.minRadiusPx);
    putObject(o, "look", look);
    return o;
}

QJsonObject SceneWriter::exportSettingsJson(const ExportSettings& e)
{
    QJsonObject o;
    putBool(o, "png", e.png, true);
    putBool(o, "ply", e.ply, false);
    putBool(o, "csv", e.csv, false);
    putString(o, "video", e.video);
    if (e.firstFrame)
        o.insert(L("firstFrame"), static_cast<double>(*e.firstFrame));
    if (e.lastFrame)
        o.insert(L("lastFrame"), static_cast<double>(*e.lastFrame));
    return o;
}

QJsonObject SceneWriter::sourceJson(const Source& src)
{
    const sim::SourceDef& s = src.def;
    const sim::SourceDef d;
    QJsonObject o;
    o.insert(L("id"), static_cast<double>(s.id));
    putString(o, "name", QString::fromStdString(s.name));
    o.insert(L("shape"), enumName(sourceShapeNames(), s.shape));
    if (src.fromShape)
        o.insert(L("fromShape"), static_cast<double>(*src.fromShape));
    putVec(o, "center", s.center, d.center);
    putReal(o, "radius", s.radius, d.radius);
    putVec(o, "halfExtents", s.halfExtents, d.halfExtents);
    putList(o, "points", s.points);
    putList(o, "pointColors", s.pointColors);
    putInt(o, "count", static_cast<std::int64_t>(s.count), static_cast<std::int64_t>(d.count));
    putEnum(o, "emission", emissionNames(), s.emission, std::optional(d.emission));
    putReal(o, "rate", s.rate, d.rate);
    putReal(o, "startFrame", src.startFrame, 0.0);
    putVec(o, "color", s.color, d.color);
    putReal(o, "colorJitter", s.colorJitter, d.colorJitter);
    putReal(o, "size", s.size, d.size);
    putReal(o, "sizeJitter", s.sizeJitter, d.sizeJitter);
    putVec(o, "velocity", s.velocity, d.velocity);
    putReal(o, "velocityJitter", s.velocityJitter, d.velocityJitter);
    putReal(o, "positionJitter", s.positionJitter, d.positionJitter);
    return o;
}

QJsonObject SceneWriter::forceJson(const Force& force)
{
    const sim::ForceDef& f = force.def;
    const sim::ForceDef d;
    QJsonObject o;
    o.insert(L("id"), static_cast<double>(f.id));
    putString(o, "name", QString::fromStdString(f.name));
    o.insert(L("kind"), enumName(forceKindNames(), f.kind));
    putBool(o, "enabled", f.enabled, true);
    putReal(o, "strength", f.strength, d.strength);
    putVec(o, "direction", f.direction, d.direction);
    putVec(o, "center", f.center, d.center);
    putVec(o, "axis", f.axis, d.axis);
    putReal(o, "falloff", f.falloff, d.falloff);
    putReal(o, "linear", f.linear, d.linear);
    putReal(o, "quadratic", f.quadratic, d.quadratic);
    putVec(o, "velocity", f.velocity, d.velocity);
    putReal(o, "frequency", f.frequency, d.frequency);
    putInt(o, "octaves", f.octaves, d.octaves);
    putReal(o, "speed", f.speed, d.speed);
    putInt(o, "seed", static_cast<std::int64_t>(f.seed), 0);
    putReal(o, "decay", f.decay, d.decay);
    putRegion(o, "region", f.region);
    putReal(o, "startFrame", force.startFrame, 0.0);
    if (force.endFrame)
        o.insert(L("endFrame"), *force.endFrame);
    return o;
}

QJsonObject SceneWriter::shapeJson(const Shape& s)
{
    QJsonObject o;
    o.insert(L("id"), static_cast<double>(s.id));
    putString(o, "name", QString::fromStdString(s.name));
    o.insert(L("origin"), enumName(originNames(), s.origin));
    switch (s.origin) {
    case ShapeOrigin::Drawn: {
        QJsonArray polys;
        for (const auto& part : s.polygons.parts) {
            QJsonObject p;
            p.insert(L("outer"), ring(part.outer));
            if (!part.holes.empty()) {
                QJsonArray holes;
                for (const auto& h : part.holes)
                    holes.append(ring(h));
                p.insert(L("holes"), holes);
            }
            polys.append(p);
        }
        o.insert(L("polygons"), polys);
        break;
    }
    case ShapeOrigin::Text: {
        const TextOrigin d;
        QJsonObject t;
        t.insert(L("text"), s.text.text);
        if (s.text.fontFamily != d.fontFamily)
            t.insert(L("fontFamily"), s.text.fontFamily);
        if (!s.text.fontFile.file.isEmpty() || s.text.fontFile.embedded())
            t.insert(L("fontFile"), assetJson(s.text.fontFile));
        putReal(t, "pixelSize", s.text.pixelSize, d.pixelSize);
        putInt(t, "weight", s.text.weight, d.weight);
        putBool(t, "italic", s.text.italic, d.italic);
        o.insert(L("text"), t);
        break;
    }
    case ShapeOrigin::Svg: {
        QJsonObject v = assetJson(s.asset);
        putBool(v, "outlineStrokes", s.outlineStrokes, true);
        o.insert(L("svg"), v);
        break;
    }
    case ShapeOrigin::Image: {
        const ImageOrigin d;
        QJsonObject v = assetJson(s.asset);
        putEnum(v, "channel", channelNames(), s.image.channel, std::optional(d.channel));
        putReal(v, "threshold", s.image.threshold, d.threshold);
        putInt(v, "stride", s.image.stride, d.stride);
        putInt(v, "count", static_cast<std::int64_t>(s.image.count), 0);
        putInt(v, "seed", static_cast<std::int64_t>(s.image.seed), 0);
        o.insert(L("image"), v);
        break;
    }
    }
    const Placement& p = s.placement;
    QJsonObject pl;
    if (p.fit) {
        QJsonObject fit;
        fit.insert(L("min"), point2(p.fit->min));
        fit.insert(L("max"), point2(p.fit->max));
        pl.insert(L("fit"), fit);
    }
    putReal(pl, "fitMargin", p.fitMargin, 0.0);
    putReal(pl, "scale", p.scale, 1.0);
    putReal(pl, "rotationDegrees", p.rotationDegrees, 0.0);
    if (p.offsetX != 0.0 || p.offsetY != 0.0)
        pl.insert(L("offset"), QJsonArray{p.offsetX, p.offsetY});
    putObject(o, "placement", pl);
    return o;
}

QJsonObject SceneWriter::keyframeJson(const Keyframe& k)
{
    QJsonObject o;
    o.insert(L("id"), static_cast<double>(k.id));
    putString(o, "name", QString::fromStdString(k.name));
    o.insert(L("kind"), enumName(keyframeKindNames(), k.kind));
    putBool(o, "enabled", k.enabled, true);
    o.insert(L("activation"), k.activation);
    o.insert(L("arrival"), k.arrival);

    const sim::WeightDef dw;
    QJsonObject w;
    putEnum(w, "function", weightNames(), k.weight.function, std::optional(dw.function));
    putReal(w, "value", k.weight.value, dw.value);
    if (!k.weight.curve.empty()) {
        QJsonArray c;
        for (double v : k.weight.curve)
            c.append(v);
        w.insert(L("curve"), c);
    }
    putObject(o, "weight", w);
    putReal(o, "rMin", k.rMin, 0.0);

    const sim::SelectionDef ds;
    QJsonObject s;
    putEnum(s, "mode", selectionModeNames(), k.selection.mode, std::optional(ds.mode));
    putReal(s, "fraction", k.selection.fraction, ds.fraction);
    putInt(s, "count", static_cast<std::int64_t>(k.selection.count), 0);
    putInt(s, "idFirst", k.selection.idFirst, 0);
    putInt(s, "idLast", k.selection.idLast, 0);
    putRegion(s, "region", k.selection.region);
    putInt(s, "group", k.selection.group, 0);
    putInt(s, "seed", static_cast<std::int64_t>(k.selection.seed), 0);
    putObject(o, "selection", s);

    const Target dt;
    const Target& t = k.target;
    if (k.kind == sim::KeyframeKind::Position || !(t == dt)) {
        QJsonObject to;
        to.insert(L("kind"), enumName(targetKindNames(), t.kind));
        putList(to, "points", t.points);
        putList(to, "colors", t.colors);
        putEnum(to, "pairing", pairingNames(), t.pairing, std::optional(dt.pairing));
        putReal(to, "snapshotFrame", t.snapshotFrame, 0.0);
        if (t.kind == TargetKind::Shape || t.kind == TargetKind::Image || t.shape != 0)
            to.insert(L("shape"), static_cast<double>(t.shape));
        putReal(to, "z", t.z, 0.0);
        putEnum(to, "sampling", samplingNames(), t.sampling, std::optional(dt.sampling));
        putEnum(to, "assignment", assignmentNames(), t.assignment, std::optional(dt.assignment));
        if (t.morphFrom)
            to.insert(L("morphFrom"), static_cast<double>(*t.morphFrom));
        QJsonObject m;
        putInt(m, "samples", t.morph.samples, dt.morph.samples);
        putReal(m, "stretchWeight", t.morph.stretchWeight, dt.morph.stretchWeight);
        putReal(m, "bendWeight", t.morph.bendWeight, dt.morph.bendWeight);
        putObject(to, "morph", m);
        o.insert(L("target"), to);
    }

    const Hold dh;
    QJsonObject h;
    putReal(h, "durationFrames", k.hold.durationFrames, dh.durationFrames);
    putReal(h, "stiffness", k.hold.stiffness, dh.stiffness);
    putReal(h, "jitter", k.hold.jitter, dh.jitter);
    putObject(o, "hold", h);

    QJsonObject rel;
    putVec(rel, "kick", k.release.kick, sim::Vec3(0.0, 0.0, 0.0));
    putReal(rel, "kickJitter", k.release.kickJitter, 0.0);
    putObject(o, "release", rel);

    const sim::AttributeDef& a = k.attributes;
    QJsonObject at;
    if (a.color)
        at.insert(L("color"), array(*a.color));
    if (a.opacity)
        at.insert(L("opacity"), *a.opacity);
    if (a.size)
        at.insert(L("size"), *a.size);
    if (a.velocity)
        at.insert(L("velocity"), array(*a.velocity));
    putList(at, "particleColors", a.particleColors);
    if (k.colorsFromImage)
        at.insert(L("colorsFromImage"), static_cast<double>(*k.colorsFromImage));
    putObject(o, "attributes", at);

    if (!k.density.areas.empty()) {
        const Density dd;
        QJsonObject d;
        QJsonArray areas;
        for (const auto& area : k.density.areas) {
            QJsonObject ao;
            ao.insert(L("shape"), static_cast<double>(area.shape));
            putReal(ao, "z", area.z, 0.0);
            putInt(ao, "count", static_cast<std::int64_t>(area.count), 0);
            putReal(ao, "fraction", area.fraction, 0.0);
            areas.append(ao);
        }
        d.insert(L("areas"), areas);
        putEnum(d, "method", densityMethodNames(), k.density.method, std::optional(dd.method));
        putInt(d, "maxDepth", k.density.maxDepth, dd.maxDepth);
        o.insert(L("density"), d);
    }

    const sim::PlausibilityDef dp;
    const sim::PlausibilityDef& pl = k.plausibility;
    QJsonObject po;
    putBool(po, "enabled", pl.enabled, dp.enabled);
    putInt(po, "window", pl.window, dp.window);
    putInt(po, "cadence", pl.cadence, dp.cadence);
    putInt(po, "maxAttempts", pl.maxAttempts, dp.maxAttempts);
    putReal(po, "threshold", pl.threshold, dp.threshold);
    putReal(po, "level", pl.level, dp.level);
    putReal(po, "sigmaD", pl.sigmaD, dp.sigmaD);
    putReal(po, "k", pl.k, dp.k);
    putReal(po, "c", pl.c, dp.c);
    putBool(po, "viability", pl.viability, dp.viability);
    putReal(po, "detour", pl.detour, dp.detour);
    putObject(o, "plausibility", po);
    return o;
}

QJsonObject SceneWriter::obstacleJson(const Obstacle& obstacle)
{
    const sim::ObstacleDef& b = obstacle.def;
    const sim::ObstacleDef d;
    QJsonObject o;
    o.insert(L("id"), static_cast<double>(b.id));
    putString(o, "name", QString::fromStdString(b.name));
    o.insert(L("kind"), enumName(obstacleKindNames(), b.kind));
    putBool(o, "enabled", b.enabled, d.enabled);
    if (b.center.x() != 0.0 || b.center.y() != 0.0)
        o.insert(L("center"), QJsonArray{b.center.x(), b.center.y()});
    putReal(o, "radius", b.radius, d.radius);
    if (obstacle.fromShape)
        o.insert(L("fromShape"), static_cast<double>(*obstacle.fromShape));
    putReal(o, "restitution", b.restitution, d.restitution);
    putReal(o, "friction", b.friction, d.friction);
    return o;
}

QJsonObject SceneWriter::sceneJson(const Scene& scene)
{
    QJsonObject root;
    root.insert(L("format"), L(kFormatName));
    root.insert(L("version"), kCurrentVersion);
    root.insert(L("settings"), settingsJson(scene.settings));
    auto list = [&](const char* key, const auto& items, auto toJson) {
        if (items.empty())
            return;
        QJsonArray a;
        for (const auto& item : items)
            a.append(toJson(item));
        root.insert(L(key), a);
    };
    list("sources", scene.sources, &SceneWriter::sourceJson);
    list("forces", scene.forces, &SceneWriter::forceJson);
    list("shapes", scene.shapes, &SceneWriter::shapeJson);
    list("keyframes", scene.keyframes, &SceneWriter::keyframeJson);
    list("obstacles", scene.obstacles, &SceneWriter::obstacleJson);
    putObject(root, "export", exportSettingsJson(scene.exportSettings));
    return root;
}

QByteArray SceneWriter::write(const Scene& scene)
{
    return QJsonDocument(sceneJson(scene)).toJson(QJsonDocument::Indented);
}

void SceneWriter::writeFile(const Scene& scene, const QString& path)
{
    const QByteArray bytes = write(scene);
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        throw DocumentError(QString(), QStringLiteral("%1: cannot write (%2)").arg(path, file.errorString()));
    // QSaveFile buffers: a failing write (disk full, file size limit) may only surface at flush,
    // and Qt 6.4 then still commits the short file over the old one. Flush and check first.
    if (file.write(bytes) != bytes.size() || !file.flush() || file.error() != QFileDevice::NoError) {
        const QString why = file.errorString();
        file.cancelWriting();
        file.commit(); // with writing cancelled this only removes the temporary file
        throw DocumentError(QString(), QStringLiteral("%1: write failed (%2)").arg(path, why));
    }
    if (!file.commit())
        throw DocumentError(QString(), QStringLiteral("%1: could not save (%2)").arg(path, file.errorString()));
}

} // namespace ks::doc
