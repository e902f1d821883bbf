#include "version.h"

namespace ks {

QString versionString()
{
    return QStringLiteral(KEYSWARM_VERSION);
}

} // namespace ks
