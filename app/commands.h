#pragma once

#include "command_line.h"

namespace ks::app {

/// Exit codes of every command.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;  ///< an internal failure (a bug, a full disk, ffmpeg crashed)
inline constexpr int kExitBadInput = 2; ///< the user's input: options, files, document contents
/// A signal (Ctrl-C's SIGINT, or SIGTERM) ends a command with 128 + its number, as shells report
/// it: 130 or 143. During an export, whole frames and a manifest that says where it stopped
/// remain; before it, nothing is written.
inline constexpr int kExitSignalBase = 128;

/// argv[1] of the child that checks whether a display can be opened (exit 0) before the editor
/// starts; not part of the documented command line.
inline constexpr char kProbeDisplayArgument[] = "--probe-display";

/// Creates the application object the command needs and runs it; returns the exit code.
/// Errors are reported on stderr as one line naming the file and the JSON path or option.
int run(const CommandLine& commandLine, int& argc, char** argv);

} // namespace ks::app
