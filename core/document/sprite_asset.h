#pragma once

#include "document/scene.h"
#include "render/sprite.h"

#include <QDir>

#include <memory>

namespace ks::doc {

/// The look's sprite picture, decoded (null unless the sprite is an image): the embedded bytes,
/// else the file resolved against `baseDir` (read through QFile, so pictures in Qt resources read
/// too). A missing, unreadable or undecodable picture throws DocumentError at
/// settings.look.sprite.file (or .data when embedded).
std::shared_ptr<const render::SpriteImage> loadSpriteImage(const Settings& settings, const QDir& baseDir);

} // namespace ks::doc
