// Entry point of the `soildem` command line: registers the subcommands, parses, and turns every error into
// one line on stderr and a non-zero exit code.
#include "commands.hpp"
#include "common.hpp"

#include <CLI/CLI.hpp>

#include <iostream>

int main(int argc, char** argv) {
    CLI::App app{"soildem: DEM contact-law testbed (all quantities SI)", "soildem"};
    app.require_subcommand(1);
    app.set_version_flag("--version", "soildem 0.1.0");
    soildem::cli::add_laws_command(app);
    soildem::cli::add_collide_command(app);
    soildem::cli::add_force_curve_command(app);
#ifdef SOILDEM_HAVE_REPOSE
    soildem::cli::add_repose_command(app);
    soildem::cli::add_sweep_command(app);
#endif
    return soildem::cli::run_guarded(app, argc, argv);
}
