#pragma once

// Undoable edits of a number field's sound driver (issue 28, sim/audio_driver.h), each one
// SetFieldAnimation (one undo step, checked as reading a file would check it: DocumentError
// naming the field, nothing pushed):
//   driveWithSound(doc, kind, id, field, driver)  the field follows the soundtrack (set or edit the
//                                                 driver; its keys or plain value are replaced)
//   removeDriver(doc, kind, id, field)            a plain value again: the driver's `min`
//   bakeDriverToKeys(doc, kind, id, field)        the driver as ordinary linear keys, baked by
//                                                 doc::Soundtrack::resolve, the scene builder's own
//                                                 function: the same value at every frame as the
//                                                 live driver. DocumentError when the field is not
//                                                 driven or the soundtrack cannot be decoded.

#include "document/commands/animation_commands.h"
#include "sim/audio_driver.h"

namespace ks::doc {

SetFieldAnimation* driveWithSound(Document* document, ItemKind kind, std::uint32_t id, const FieldInfo& field,
                                  const sim::AudioDriver& driver);
SetFieldAnimation* removeDriver(Document* document, ItemKind kind, std::uint32_t id, const FieldInfo& field);
SetFieldAnimation* bakeDriverToKeys(Document* document, ItemKind kind, std::uint32_t id,
                                    const FieldInfo& field);

/// The driver the field follows, nullptr when it is not driven.
const sim::AudioDriver* fieldDriver(const Scene& scene, ItemKind kind, std::uint32_t id,
                                    const FieldInfo& field);

} // namespace ks::doc
