#pragma once
// The robodojo command line: subcommand dispatch and the mapping of failures to exit codes.

namespace dojo::app {

/// Parses the command line and runs the chosen subcommand. Returns 0 on success, 2 for bad input
/// (after printing exactly one line on stderr naming file, line and key where known), 1 for an
/// internal failure, 130/143 when training was interrupted by SIGINT/SIGTERM. Without a
/// subcommand it prints the help and returns 0.
int runCli(int argc, char** argv);

}  // namespace dojo::app
