#pragma once

// Private to keyswarm_core: the reader's streaming pre-scan of a document.

#include <QByteArray>

namespace ks::doc {

/// One streaming pass over a JSON text before QJsonDocument builds it, refusing with a
/// DocumentError at the JSON path what the parser would silently accept or what would cost memory
/// out of proportion to the limits: a key repeated in one object (QJsonDocument keeps the last, so
/// a duplicated field would be ignored without a word) and more than kMaxJsonValues values. Its
/// own memory is the keys of the objects open at one moment. Syntax errors and too deep nesting are
/// left to QJsonDocument, which reports them with their offset.
void scanJson(const QByteArray& json);

} // namespace ks::doc
