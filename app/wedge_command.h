#pragma once

#include "command_line.h"

#include <QSize>
#include <QString>
#include <QStringList>
#include <optional>

namespace ks::app {

/// `keyswarm wedge FILE -o DIR --vary PATH=VALUES ... [--frames A-B] [--size WxH]
/// [--rank plausibility|smoothness|travel] [--threads N]`: every combination of the varied fields
/// rendered at a preview size, scored with the engine's own diagnostics, ranked best first into
/// DIR/wedge.json and DIR/contact_sheet.png. Parses its own arguments (argv[1] is "wedge") and
/// returns the exit code: 0, 2 for bad input (one line), 1 for a failure, 130/143 interrupted.
int runWedgeCommand(int argc, char** argv);

/// What `farm slurm --wedge` checks before it writes a script: FILE read, every --vary resolved and
/// every combination's values accepted, the frames inside the scene and the rank possible, as
/// `keyswarm wedge` itself would. Returns the number of variations (array tasks), or -1 with the
/// one-line message in *error.
int checkWedge(const QString& file, const QStringList& vary, const std::optional<FrameRange>& frames, const QSize& size,
               const QString& rank, QString* error);

/// The `keyswarm help wedge` text.
const char* wedgeHelp();

} // namespace ks::app
