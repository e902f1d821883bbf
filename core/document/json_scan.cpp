#include "document/json_scan.h"

#include "document/document_error.h"
#include "document/json_reading.h"
#include "document/limits.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QSet>
#include <QString>

#include <cstdint>
#include <vector>

namespace ks::doc {

namespace {

/// The scan stops at the first syntax error; QJsonDocument then reports it.
struct SyntaxStop
{
};

/// QJsonDocument's own nesting limit.
constexpr int kMaxParserDepth = 1024;

class Scanner
{
public:
    explicit Scanner(const QByteArray& json) : m_p(json.constData()), m_end(json.constData() + json.size()) {}

    void document()
    {
        skipSpace();
        value(0);
    }

private:
    /// One step of the path to the value being scanned: an object key or an array index.
    struct Step
    {
        QString key;
        qsizetype index = -1;
    };

    QString path() const
    {
        QString p;
        for (const Step& s : m_path)
            p = s.index >= 0 ? pathAt(p, s.index) : pathOf(p, s.key);
        return p;
    }

    char peek() const
    {
        if (m_p == m_end)
            throw SyntaxStop{};
        return *m_p;
    }

    void skipSpace()
    {
        while (m_p != m_end && (*m_p == ' ' || *m_p == '\t' || *m_p == '\n' || *m_p == '\r'))
            ++m_p;
    }

    void value(int depth)
    {
        if (++m_values > kMaxJsonValues)
            throw DocumentError(path(), QStringLiteral("the document holds more than %1 JSON values (the limit "
                                                       "that bounds the memory a document may take)")
                                            .arg(kMaxJsonValues));
        const char c = peek();
        if (c == '{' || c == '[') {
            // Qt's parser refuses deeper documents itself ("too deeply nested document"); here the
            // bound only keeps this recursion off the end of the stack.
            if (depth >= kMaxParserDepth)
                throw SyntaxStop{};
            if (c == '{')
                object(depth + 1);
            else
                array(depth + 1);
        } else if (c == '"') {
            string(nullptr);
        } else {
            // A number or a literal: its characters only; QJsonDocument checks the spelling.
            while (m_p != m_end && *m_p != ',' && *m_p != ']' && *m_p != '}' && *m_p != ' ' && *m_p != '\t' &&
                   *m_p != '\n' && *m_p != '\r')
                ++m_p;
        }
    }

    void object(int depth)
    {
        ++m_p; // '{'
        QSet<QString> keys;
        m_path.push_back({});
        skipSpace();
        if (peek() == '}') {
            ++m_p;
            m_path.pop_back();
            return;
        }
        for (;;) {
            if (peek() != '"')
                throw SyntaxStop{};
            QString key;
            string(&key);
            m_path.back().key = key;
            if (keys.contains(key))
                throw DocumentError(path(), QStringLiteral("appears twice in one object (a JSON reader keeps "
                                                           "only one of them)"));
            keys.insert(key);
            skipSpace();
            if (peek() != ':')
                throw SyntaxStop{};
            ++m_p;
            skipSpace();
            value(depth);
            skipSpace();
            const char c = peek();
            ++m_p;
            if (c == '}')
                break;
            if (c != ',')
                throw SyntaxStop{};
            skipSpace();
        }
        m_path.pop_back();
    }

    void array(int depth)
    {
        ++m_p; // '['
        m_path.push_back({QString(), 0});
        skipSpace();
        if (peek() == ']') {
            ++m_p;
            m_path.pop_back();
            return;
        }
        for (;;) {
            value(depth);
            skipSpace();
            const char c = peek();
            ++m_p;
            if (c == ']')
                break;
            if (c != ',')
                throw SyntaxStop{};
            ++m_path.back().index;
            skipSpace();
        }
        m_path.pop_back();
    }

    /// Skips a string; with `decoded`, also decodes it (escapes included, so "a" and "\u0061" are
    /// the same key, as they are to QJsonDocument).
    void string(QString* decoded)
    {
        ++m_p; // '"'
        const char* start = m_p;
        bool escaped = false;
        while (peek() != '"') {
            if (*m_p == '\\') {
                escaped = true;
                ++m_p;
                peek();
            }
            ++m_p;
        }
        const char* stop = m_p++;
        if (!decoded)
            return;
        if (!escaped) {
            *decoded = QString::fromUtf8(start, stop - start);
            return;
        }
        // The JSON parser itself decodes the quoted text exactly as it will for the document.
        const QByteArray quoted = QByteArray("[") + QByteArray(start - 1, stop - start + 2) + "]";
        *decoded = QJsonDocument::fromJson(quoted).array().at(0).toString();
    }

    const char* m_p;
    const char* m_end;
    std::int64_t m_values = 0;
    std::vector<Step> m_path;
};

} // namespace

void scanJson(const QByteArray& json)
{
    try {
        Scanner(json).document();
    } catch (const SyntaxStop&) {
    }
}

} // namespace ks::doc
