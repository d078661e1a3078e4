// Entry point of the `soildem` command line: registers the subcommands, parses, and turns every error into
// one line on stderr and a non-zero exit code.
#include "commands.hpp"
#include "common.hpp"

#include <CLI/CLI.hpp>

#include <cstdlib>
#include <iostream>

#include <unistd.h>

int main(int argc, char** argv) {
    // OpenMP threads that spin while they wait (libgomp's default) take the cycles of the thread that works
    // when the two vCPUs share a core: measured 0.86x with two threads spinning, 1.9x with passive waiting
    // (scripts/bench/results/peer.md). libgomp reads the policy when it loads, so set it and start again.
    if (std::getenv("OMP_WAIT_POLICY") == nullptr) {
        setenv("OMP_WAIT_POLICY", "passive", 1);
        execv("/proc/self/exe", argv);  // returns only on failure: then carry on with the default policy
    }
    CLI::App app{"soildem: DEM contact-law testbed (all quantities SI)", "soildem"};
    app.require_subcommand(1);
    app.set_version_flag("--version", "soildem 0.1.0");
    soildem::cli::add_laws_command(app);
    soildem::cli::add_collide_command(app);
    soildem::cli::add_force_curve_command(app);
#ifdef SOILDEM_HAVE_REPOSE
    soildem::cli::add_repose_command(app);
    soildem::cli::add_sweep_command(app);
    soildem::cli::add_report_command(app);
    soildem::cli::add_calibrate_command(app);
    soildem::cli::add_compare_command(app);
    soildem::cli::add_diagnose_command(app);
    soildem::cli::add_sensitivity_command(app);
    soildem::cli::add_export_command(app);
#endif
    return soildem::cli::run_guarded(app, argc, argv);
}
