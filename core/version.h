#pragma once

#include <QString>

namespace ks {

/// The product version, e.g. "0.1.0", as `keyswarm --version` and the manifest report it.
QString versionString();

} // namespace ks
