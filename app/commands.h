#pragma once

#include "command_line.h"

namespace ks::app {

/// Exit codes of every command.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;  ///< an internal failure (a bug, a full disk, ffmpeg crashed)
inline constexpr int kExitBadInput = 2; ///< the user's input: options, files, document contents
/// Ctrl-C during an export: 128 + SIGINT, as shells report it; whole frames and a manifest remain.
inline constexpr int kExitInterrupted = 130;

/// argv[1] of the child that checks whether a display can be opened (exit 0) before the editor
/// starts; not part of the documented command line.
inline constexpr char kProbeDisplayArgument[] = "--probe-display";

/// Creates the application object the command needs and runs it; returns the exit code.
/// Errors are reported on stderr as one line naming the file and the JSON path or option.
int run(const CommandLine& commandLine, int& argc, char** argv);

} // namespace ks::app
