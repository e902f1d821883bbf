#pragma once

// Test helper: edit a JSON document at a path like "keyframes[0].target.shape".

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonValue>
#include <QRegularExpression>
#include <QStringList>

namespace ks::doc::test {

/// "keyframes[0].target.shape" -> {"keyframes", "0", "target", "shape"}; array indices are digits.
inline QStringList splitPath(const QString& path)
{
    QString p = path;
    p.replace(QLatin1Char('['), QLatin1Char('.')).remove(QLatin1Char(']'));
    return p.split(QLatin1Char('.'), Qt::SkipEmptyParts);
}

/// `root` with the value at `keys` replaced (an undefined value removes it).
inline QJsonValue edited(const QJsonValue& root, const QStringList& keys, const QJsonValue& value)
{
    if (keys.isEmpty())
        return value;
    bool isIndex = false;
    const int index = keys.front().toInt(&isIndex);
    if (isIndex && root.isArray()) {
        QJsonArray a = root.toArray();
        const QJsonValue child = edited(a.at(index), keys.mid(1), value);
        if (child.isUndefined() && keys.size() == 1)
            a.removeAt(index);
        else if (index >= a.size())
            a.append(child);
        else
            a[index] = child;
        return a;
    }
    QJsonObject o = root.toObject();
    const QJsonValue child = edited(o.value(keys.front()), keys.mid(1), value);
    if (child.isUndefined())
        o.remove(keys.front());
    else
        o.insert(keys.front(), child);
    return o;
}

inline QByteArray withValue(const QByteArray& json, const QString& path, const QJsonValue& value)
{
    const QJsonValue root = QJsonDocument::fromJson(json).object();
    return QJsonDocument(edited(root, splitPath(path), value).toObject()).toJson();
}

inline QByteArray withoutKey(const QByteArray& json, const QString& path)
{
    return withValue(json, path, QJsonValue(QJsonValue::Undefined));
}

} // namespace ks::doc::test
