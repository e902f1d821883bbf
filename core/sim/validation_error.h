#pragma once

#include <stdexcept>
#include <string>

namespace ks::sim {

/// A scene parameter the engine refuses. what() is "<field>: <message>", the field written as a
/// JSON-path-like name that matches the Def field names, e.g.
/// "keyframes[2].arrival: must be after activation (12)".
class ValidationError : public std::runtime_error
{
public:
    ValidationError(const std::string& field, const std::string& message)
        : std::runtime_error(field + ": " + message), m_field(field)
    {
    }

    /// The offending field, e.g. "keyframes[2].arrival".
    const std::string& field() const { return m_field; }

private:
    std::string m_field;
};

} // namespace ks::sim
