#include "document/migrations.h"

#include "document/document_error.h"
#include "document/json_reading.h"
#include "document/scene_format.h"

#include <QJsonArray>

#include <cmath>

namespace ks::doc {

namespace {

QString L(const char* s)
{
    return QString::fromLatin1(s);
}

// Seconds -> frames on the step grid. Non-numbers are left alone: the reader reports them at their
// (renamed) path after the migration.
struct SecondsToFrames
{
    double fps;
    double substeps;

    void rename(QJsonObject& o, const char* from, const char* to) const
    {
        const QString f = L(from);
        if (!o.contains(f))
            return;
        const QJsonValue v = o.take(f);
        if (v.isDouble() && std::isfinite(v.toDouble()))
            o.insert(L(to), std::round(v.toDouble() * fps * substeps) / substeps);
        else
            o.insert(L(to), v);
    }
};

template <typename F>
void forEachObject(QJsonObject& root, const char* key, F f)
{
    const QString k = L(key);
    if (!root.value(k).isArray())
        return;
    QJsonArray a = root.value(k).toArray();
    for (qsizetype i = 0; i < a.size(); ++i) {
        if (!a[i].isObject())
            continue;
        QJsonObject o = a[i].toObject();
        f(o);
        a[i] = o;
    }
    root.insert(k, a);
}

void editChild(QJsonObject& o, const char* key, auto f)
{
    const QString k = L(key);
    if (!o.value(k).isObject())
        return;
    QJsonObject child = o.value(k).toObject();
    f(child);
    o.insert(k, child);
}

} // namespace

QJsonObject migrateV0ToV1(QJsonObject root)
{
    QJsonObject settings = root.value(L("settings")).toObject();
    // fps and substeps are needed to convert; bad ones are reported by the reader later, so a
    // neutral grid keeps the conversion defined meanwhile.
    const QJsonValue fpsValue = settings.value(L("fps"));
    const QJsonValue subValue = settings.value(L("substeps"));
    const double fps = fpsValue.isDouble() && fpsValue.toDouble() >= 1 && fpsValue.toDouble() <= 1000
        ? std::floor(fpsValue.toDouble()) : 30.0;
    const double sub = subValue.isDouble() && subValue.toDouble() >= 1 && subValue.toDouble() <= 1000
        ? std::floor(subValue.toDouble()) : 4.0;
    const SecondsToFrames conv{fps, sub};

    if (root.value(L("settings")).isObject()) {
        if (settings.contains(L("durationSeconds"))) {
            const QJsonValue v = settings.take(L("durationSeconds"));
            settings.insert(L("durationFrames"),
                            v.isDouble() && std::isfinite(v.toDouble()) ? QJsonValue(std::ceil(v.toDouble() * fps)) : v);
        }
        QJsonObject view;
        if (settings.contains(L("viewCenter")))
            view.insert(L("center"), settings.take(L("viewCenter")));
        if (settings.contains(L("viewHeight")))
            view.insert(L("height"), settings.take(L("viewHeight")));
        if (!view.isEmpty())
            settings.insert(L("view"), view);
        root.insert(L("settings"), settings);
    }
    forEachObject(root, "sources", [&](QJsonObject& s) { conv.rename(s, "startSeconds", "startFrame"); });
    forEachObject(root, "forces", [&](QJsonObject& f) {
        conv.rename(f, "startSeconds", "startFrame");
        conv.rename(f, "endSeconds", "endFrame");
    });
    forEachObject(root, "keyframes", [&](QJsonObject& k) {
        conv.rename(k, "activationSeconds", "activation");
        conv.rename(k, "arrivalSeconds", "arrival");
        editChild(k, "hold", [&](QJsonObject& h) { conv.rename(h, "durationSeconds", "durationFrames"); });
        editChild(k, "target", [&](QJsonObject& t) { conv.rename(t, "snapshotSeconds", "snapshotFrame"); });
    });
    root.insert(L("version"), kVersion1);
    return root;
}

QJsonObject migrateV1ToV2(QJsonObject root)
{
    root.insert(L("version"), kVersion2);
    return root;
}

QJsonObject migrateToCurrent(QJsonObject root)
{
    using Migration = QJsonObject (*)(QJsonObject);
    // Index v holds the migration from version v to v + 1, in order.
    static constexpr Migration kMigrations[] = {&migrateV0ToV1, &migrateV1ToV2};
    static_assert(std::size(kMigrations) == kCurrentVersion, "one migration per older version");

    const QJsonValue v = root.value(L("version"));
    if (v.isUndefined())
        throw DocumentError(L("version"), L("is missing"));
    if (!v.isDouble() || v.toDouble() != std::floor(v.toDouble()) || !std::isfinite(v.toDouble()))
        throw DocumentError(L("version"), L("must be an integer"));
    const double version = v.toDouble();
    if (version < 0)
        throw DocumentError(L("version"), QStringLiteral("must be >= 0 (got %1)").arg(version));
    if (version > kCurrentVersion)
        throw DocumentError(L("version"), QStringLiteral("%1 is newer than this Keyswarm understands (%2); update "
                                                         "Keyswarm").arg(version).arg(kCurrentVersion));
    for (int from = static_cast<int>(version); from < kCurrentVersion; ++from)
        root = kMigrations[from](std::move(root));
    return root;
}

} // namespace ks::doc
