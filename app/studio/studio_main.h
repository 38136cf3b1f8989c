#pragma once
// The studio's entry point, called by the robodojo executable when no subcommand is given.

namespace dojo::app {

/// Runs the studio until its window closes and returns the exit code. Accepts
/// `--workspace DIR` (else ROBODOJO_WORKSPACE, else ~/RoboDojo); runs go to <workspace>/runs.
int runStudio(int argc, char** argv);

}  // namespace dojo::app
