// Writing a repose run: one HDF5 file (parameters as JSON beside the results, final particle states,
// heap profile and fit), an XDMF file beside it for ParaView, and a gnuplot PNG of the heap from the side.
// Every file is written to a temporary name and renamed, so a crash never leaves half a file.
#pragma once

#include "config.hpp"
#include "repose.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace soildem {

/// The scalar figures of a run, with the key names the CLI prints.
nlohmann::json result_json(const ReposeResult&);

/// Writes FILE.h5 and FILE.xdmf (same stem).
void write_repose_hdf5(const std::string& path, const ReposeConfig&, const ReposeResult&);

/// The particle positions and radii of a result file written by write_repose_hdf5: group "particles" (the final
/// state, for pictures) or "fill" (the settled fill before the lift, for `soildem export repose --packing`).
/// Throws std::runtime_error naming the file when it cannot be read.
struct ParticleSnapshot {
    std::vector<Vec3> position;
    std::vector<double> radius;
};
ParticleSnapshot read_particles_hdf5(const std::string& path, const std::string& group = "particles");

/// Gnuplot PNG: particles projected on the x-z plane, the flank fit lines, both angles in the title.
/// Returns false (and leaves no file) when gnuplot is not available.
bool write_heap_png(const std::string& path, const ReposeConfig&, const ReposeResult&, const std::string& title);

/// Runs a gnuplot script that must draw PNG.tmp; renames it to PNG (no half-drawn picture ever has the final name)
/// and removes the script and the `scratch` files. Returns false, leaving no PNG, when gnuplot fails or is absent.
bool draw_with_gnuplot(const std::string& png, const std::string& script, const std::vector<std::string>& scratch = {});

/// Atomic text write: PATH.tmp then rename.
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace soildem
