#pragma once

namespace ks::app {

/// `keyswarm audio FILE [--fps N] [--offset N] [--frames N] [--low-hz F] [--high-hz F] [--json]`:
/// the soundtrack's analysis (audio::analyseAudio) on stdout — tempo, the frames of onsets and
/// beats, and per frame the envelope and the low/mid/high band energies, each in [0, 1]. Parses
/// its own arguments (argv[1] is "audio") and returns the exit code: 0, or 2 for bad input (an
/// option, or a missing or damaged sound file: one line on stderr).
int runAudioCommand(int argc, char** argv);

/// The `keyswarm audio --help` text.
const char* audioHelp();

} // namespace ks::app
