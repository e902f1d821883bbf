#pragma once
// Issue 29: caches that must be refused by both readers, `keyswarm render --from-cache` and the
// Blender add-on, each made from a copy of a real cache: entries that are symbolic links leading
// out of the folder, FIFOs, directories and devices where a file should be, frame entries whose
// file name is empty or not a string, and values of the wrong type or range. Each case lists the
// words both readers' one-line message must hold; none may say anything of the file outside.

#include "cli_runner.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <functional>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>
#include <vector>

struct HostileCache
{
    QString tag;
    QString dir;
    QStringList needles; ///< all in the message (the manifest or PLY path is added by the maker)
};

/// The secret a link leading out of a cache points to: its name and size must never be echoed.
inline QString outsideSecretName()
{
    return QStringLiteral("outside-secret.ply");
}

class HostileCacheMaker
{
public:
    /// `cache`: a real cache (two or more frames, PLYs); copies go into `work`.
    HostileCacheMaker(QString cache, QString work) : m_cache(std::move(cache)), m_work(std::move(work)) {}

    QString manifestOf(const QString& dir) const { return QDir(dir).filePath(QStringLiteral("manifest.json")); }

    QJsonObject manifest() const
    {
        return QJsonDocument::fromJson(readAll(manifestOf(m_cache))).object();
    }

    /// The first frame's PLY name in the cache.
    QString firstPly() const
    {
        return manifest().value("frames").toArray().at(0).toObject().value("ply").toString();
    }

    /// A copy of the cache as `tag`, its manifest replaced by `edit` of it (when given), then `after`.
    QString copy(const QString& tag, const std::function<void(QJsonObject&)>& edit = {},
                 const std::function<bool(const QString&)>& after = {})
    {
        const QString dir = QDir(m_work).filePath(tag);
        if (!copyFolder(m_cache, dir))
            return {};
        if (edit) {
            QJsonObject m = manifest();
            edit(m);
            QFile::remove(manifestOf(dir));
            if (!writeAll(manifestOf(dir), QJsonDocument(m).toJson()))
                return {};
        }
        if (after && !after(dir))
            return {};
        return dir;
    }

    /// Every case (a character device as a PLY only for root, who may make one).
    std::vector<HostileCache> all()
    {
        std::vector<HostileCache> out;
        const QString ply = firstPly();
        const auto add = [&out](const QString& tag, const QString& dir, const QStringList& needles) {
            out.push_back({tag, dir, needles});
        };
        const QString secret = QDir(m_work).filePath(outsideSecretName());
        QFile::remove(secret);
        QFile::copy(QDir(m_cache).filePath(ply), secret); // the same size: only the place is wrong

        const auto replacePly = [ply](const std::function<bool(const QString&)>& make) {
            return [ply, make](const QString& dir) {
                const QString path = QDir(dir).filePath(ply);
                return QFile::remove(path) && make(path);
            };
        };
        // Entries that are not regular files inside the folder.
        if (const QString dir = copy(QStringLiteral("ply-link-out"), {},
                                     replacePly([secret](const QString& p) { return QFile::link(secret, p); }));
            !dir.isEmpty())
            add(QStringLiteral("ply-link-out"), dir,
                {QDir(dir).filePath(ply) + QStringLiteral(": leads outside the cache folder")});
        if (const QString dir = copy(QStringLiteral("manifest-link-out"), {}, [this](const QString& d) {
                const QString outside = QDir(m_work).filePath(QStringLiteral("outside-manifest.json"));
                QFile::remove(outside);
                return QFile::copy(manifestOf(d), outside) && QFile::remove(manifestOf(d)) &&
                       QFile::link(outside, manifestOf(d));
            });
            !dir.isEmpty())
            add(QStringLiteral("manifest-link-out"), dir,
                {manifestOf(dir) + QStringLiteral(": "), QStringLiteral("leads outside the cache folder")});
        if (const QString dir = copy(QStringLiteral("ply-fifo"), {}, replacePly([](const QString& p) {
                return ::mkfifo(QFile::encodeName(p).constData(), 0644) == 0;
            }));
            !dir.isEmpty())
            add(QStringLiteral("ply-fifo"), dir,
                {QDir(dir).filePath(ply) + QStringLiteral(": not a regular file (a FIFO)")});
        if (const QString dir = copy(QStringLiteral("manifest-fifo"), {}, [this](const QString& d) {
                return QFile::remove(manifestOf(d)) &&
                       ::mkfifo(QFile::encodeName(manifestOf(d)).constData(), 0644) == 0;
            });
            !dir.isEmpty())
            add(QStringLiteral("manifest-fifo"), dir,
                {manifestOf(dir) + QStringLiteral(": "), QStringLiteral("not a regular file (a FIFO)")});
        if (const QString dir = copy(QStringLiteral("ply-directory"), {},
                                     replacePly([](const QString& p) { return QDir().mkpath(p); }));
            !dir.isEmpty())
            add(QStringLiteral("ply-directory"), dir,
                {QDir(dir).filePath(ply) + QStringLiteral(": not a regular file (a directory)")});
        if (const QString dir = copy(QStringLiteral("manifest-directory"), {}, [this](const QString& d) {
                return QFile::remove(manifestOf(d)) && QDir().mkpath(manifestOf(d));
            });
            !dir.isEmpty())
            add(QStringLiteral("manifest-directory"), dir,
                {manifestOf(dir) + QStringLiteral(": "), QStringLiteral("not a regular file (a directory)")});
        if (::geteuid() == 0)
            if (const QString dir = copy(QStringLiteral("ply-device"), {}, replacePly([](const QString& p) {
                    return ::mknod(QFile::encodeName(p).constData(), S_IFCHR | 0644, makedev(1, 5)) == 0; // zero
                }));
                !dir.isEmpty())
                add(QStringLiteral("ply-device"), dir,
                    {QDir(dir).filePath(ply) + QStringLiteral(": not a regular file (a device)")});

        // Frame entries and values of the wrong type or range.
        const auto frameEdit = [](int index, const std::function<void(QJsonObject&)>& edit) {
            return [index, edit](QJsonObject& m) {
                QJsonArray frames = m.value("frames").toArray();
                QJsonObject f = frames.at(index).toObject();
                edit(f);
                frames[index] = f;
                m["frames"] = frames;
            };
        };
        const auto manifestCase = [&](const QString& tag, const std::function<void(QJsonObject&)>& edit,
                                      const QStringList& needles) {
            if (const QString dir = copy(tag, edit); !dir.isEmpty())
                add(tag, dir, QStringList{manifestOf(dir) + QStringLiteral(": ")} + needles);
        };
        manifestCase(QStringLiteral("ply-empty"), frameEdit(0, [](QJsonObject& f) { f["ply"] = QString(); }),
                     {QStringLiteral("frames[0].ply: must be a")});
        manifestCase(QStringLiteral("ply-number"), frameEdit(0, [](QJsonObject& f) { f["ply"] = 7; }),
                     {QStringLiteral("frames[0].ply: must be a")});
        manifestCase(QStringLiteral("ply-null"), frameEdit(0, [](QJsonObject& f) { f["ply"] = QJsonValue::Null; }),
                     {QStringLiteral("frames[0].ply: must be a")});
        manifestCase(QStringLiteral("frame-huge"), frameEdit(0, [](QJsonObject& f) { f["frame"] = 2e6; }),
                     {QStringLiteral("frames[0].frame"), QStringLiteral("0..1000000")});
        manifestCase(QStringLiteral("count-negative"),
                     frameEdit(0, [](QJsonObject& f) { f["particleCount"] = -1; }),
                     {QStringLiteral("frames[0].particleCount")});
        manifestCase(QStringLiteral("frame-not-object"),
                     [](QJsonObject& m) {
                         QJsonArray frames = m.value("frames").toArray();
                         frames[1] = 7;
                         m["frames"] = frames;
                     },
                     {QStringLiteral("frames[1]: must be an object")});
        manifestCase(QStringLiteral("fps-string"), [](QJsonObject& m) { m["fps"] = QStringLiteral("30"); },
                     {QStringLiteral("fps: "), QStringLiteral("integer")});
        manifestCase(QStringLiteral("fps-zero"), [](QJsonObject& m) { m["fps"] = 0; },
                     {QStringLiteral("fps: "), QStringLiteral("1..1000")});
        manifestCase(QStringLiteral("scene-number"), [](QJsonObject& m) { m["scene"] = 5; },
                     {QStringLiteral("scene: must be a string")});
        manifestCase(QStringLiteral("exposure-string"),
                     [](QJsonObject& m) {
                         QJsonObject r = m.value("render").toObject();
                         r["exposure"] = QStringLiteral("1");
                         m["render"] = r;
                     },
                     {QStringLiteral("render.exposure: must be a number")});
        manifestCase(QStringLiteral("blend-number"),
                     [](QJsonObject& m) {
                         QJsonObject r = m.value("render").toObject();
                         r["blend"] = 3;
                         m["render"] = r;
                     },
                     {QStringLiteral("render.blend: expected")});
        manifestCase(QStringLiteral("background-short"),
                     [](QJsonObject& m) {
                         QJsonObject r = m.value("render").toObject();
                         r["background"] = QJsonArray{1, 2};
                         m["render"] = r;
                     },
                     {QStringLiteral("render.background: must be 4 numbers")});
        manifestCase(QStringLiteral("camera-width-string"),
                     [](QJsonObject& m) {
                         QJsonObject c = m.value("camera").toObject();
                         c["width"] = QStringLiteral("64");
                         m["camera"] = c;
                     },
                     {QStringLiteral("camera.width: must be an integer")});
        if (const QString dir = copy(QStringLiteral("manifest-array"), {}, [this](const QString& d) {
                return QFile::remove(manifestOf(d)) &&
                       writeAll(manifestOf(d), QJsonDocument(QJsonArray{manifest()}).toJson());
            });
            !dir.isEmpty())
            add(QStringLiteral("manifest-array"), dir,
                {manifestOf(dir) + QStringLiteral(": not a JSON object but an array")});
        return out;
    }

private:
    QString m_cache;
    QString m_work;
};
