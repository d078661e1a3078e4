// The subcommands of the `soildem` executable. Each lives in its own cli/<name>_command.cpp and registers
// itself on the root CLI::App; main.cpp calls every add_*_command below. To add a command: write
// cli/<name>_command.cpp defining `void add_<name>_command(CLI::App&)`, declare it here and call it from
// main.cpp (the top-level CMake builds every cli/*.cpp into the executable).
#pragma once

namespace CLI {
class App;
}

namespace soildem::cli {

void add_laws_command(CLI::App&);         ///< `soildem laws`: the laws, the 17 combinations, the rules
void add_collide_command(CLI::App&);      ///< `soildem collide`: one two-body collision
void add_force_curve_command(CLI::App&);  ///< `soildem force-curve`: F(s) / F_t(delta) along a prescribed path
void add_repose_command(CLI::App&);       ///< `soildem repose` (cli/repose_command.cpp; needs SOILDEM_HAVE_REPOSE)
void add_sweep_command(CLI::App&);        ///< `soildem sweep` (cli/sweep_command.cpp; needs SOILDEM_HAVE_REPOSE)
void add_calibrate_command(CLI::App&);    ///< `soildem calibrate` (cli/calibrate_command.cpp)
void add_report_command(CLI::App&);       ///< `soildem report`, `soildem reproduce`, `soildem claims` (cli/report_command.cpp)
void add_compare_command(CLI::App&);      ///< `soildem compare OLD NEW` (cli/compare_command.cpp)
void add_diagnose_command(CLI::App&);     ///< `soildem diagnose` and `soildem synthesize` (cli/diagnose_command.cpp)
void add_sensitivity_command(CLI::App&);  ///< `soildem sensitivity` (cli/sensitivity_command.cpp)
void add_export_command(CLI::App&);       ///< `soildem export collision|repose|table` (cli/export_command.cpp): LAMMPS decks

}  // namespace soildem::cli
