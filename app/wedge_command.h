#pragma once

namespace ks::app {

/// `keyswarm wedge FILE -o DIR --vary PATH=VALUES ... [--frames A-B] [--size WxH]
/// [--rank plausibility|smoothness|travel] [--threads N]`: every combination of the varied fields
/// rendered at a preview size, scored with the engine's own diagnostics, ranked best first into
/// DIR/wedge.json and DIR/contact_sheet.png. Parses its own arguments (argv[1] is "wedge") and
/// returns the exit code: 0, 2 for bad input (one line), 1 for a failure, 130/143 interrupted.
int runWedgeCommand(int argc, char** argv);

/// The `keyswarm help wedge` text.
const char* wedgeHelp();

} // namespace ks::app
