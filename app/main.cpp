// robodojo: the headless command line (the studio will open when no subcommand is given).
#include "app/cli/cli_app.h"

int main(int argc, char** argv) { return dojo::app::runCli(argc, argv); }
