#pragma once

#include "command_line.h"

namespace ks::app {

/// `keyswarm farm slurm` (the Slurm jobs of a shot: written, printed or submitted) and
/// `keyswarm farm finish` (the check and manifest that end a farm render). Returns the exit code;
/// errors go to stderr as one line.
int runFarm(const FarmArgs& args);

} // namespace ks::app
