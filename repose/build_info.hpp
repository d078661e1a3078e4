// Which build made a run: the compiler, the build type with its flags, the target instruction set, and the pair
// loop's path at run time. Every run file records it (a run's JSON and HDF5 results, a sweep's run summaries, each
// line of a run journal), and a sweep or a journal resumes only from runs the same build made: another compiler,
// flag or path may round differently, and a study that mixed them would be reproducible by neither. A run file
// written before builds were recorded has no build and is taken as it always was.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace soildem {

struct BuildInfo {
    std::string compiler;    ///< CMake's compiler id and version, e.g. "GNU 12.2.0"
    std::string build_type;  ///< e.g. "Release"
    std::string flags;       ///< the build type's C++ flags and the project's options, e.g. "-O3 -DNDEBUG ..."
    std::string target;      ///< "generic x86-64" (the distribution's default) or "-march=native" (SOILDEM_NATIVE)
    std::string pair_loop;   ///< the pair loop's instruction-set path this process chose (simd/pair_loop.hpp):
                             ///< "scalar", "avx2" or "avx512", bit-identical by construction, recorded all the same
};

const BuildInfo& build_info();
/// One line: "GNU 12.2.0, Release (-O3 -DNDEBUG ...), generic x86-64, pair loop scalar".
std::string build_label();

/// `run_file`'s "build" (or its "results"' "build") must be this binary's build_label(): otherwise throws
/// InvalidParameter naming `what` (the file, or a journal's line), its build and this one. No build: a file written
/// before builds were recorded, accepted.
void require_same_build(const nlohmann::json& run_file, const std::string& what);

}  // namespace soildem
