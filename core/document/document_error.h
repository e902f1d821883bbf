#pragma once

#include <QString>

#include <stdexcept>

namespace ks::doc {

/// A document the loader, the scene builder or a command refuses. what() is "<path>: <message>"
/// with the JSON path of the first problem, e.g. "keyframes[2].arrival: must be after activation";
/// an empty path (the whole file, e.g. unreadable JSON) gives just the message.
class DocumentError : public std::runtime_error
{
public:
    DocumentError(const QString& path, const QString& message)
        : std::runtime_error((path.isEmpty() ? message : path + QStringLiteral(": ") + message).toStdString()),
          m_path(path), m_message(message)
    {
    }

    /// JSON path of the offending value, e.g. "keyframes[2].arrival" ("" for the whole document).
    const QString& path() const { return m_path; }
    /// The message without the path.
    const QString& message() const { return m_message; }

private:
    QString m_path;
    QString m_message;
};

} // namespace ks::doc
