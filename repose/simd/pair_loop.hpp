// Which pair loop a run uses: the scalar one, or a vector one that evaluates 4 (AVX2) or 8 (AVX-512F) pairs at
// once with bit-identical results (pack.hpp). Chosen once per process from what the CPU has, or by the environment
// variable SOILDEM_PAIR_LOOP=scalar|avx2|avx512; the build label (build_info.hpp) records the choice. A run uses the
// vector loop only for a vector-ready model (vector_models.hpp) with one particle species, no added cohesion and
// no energy ledger; every other run, and the pairs of a list's last partial block, take the scalar loop. The run
// records the loop it used (ReposeResult::pair_loop).
#pragma once

namespace soildem {

enum class PairLoop { scalar, avx2, avx512 };

const char* pair_loop_name(PairLoop loop);
/// This binary has the loop's kernels and this CPU (and its OS) can run them.
bool pair_loop_supported(PairLoop loop);
/// The process's choice: SOILDEM_PAIR_LOOP when set (an unknown or unsupported value throws InvalidParameter
/// naming it), else the widest the CPU supports.
PairLoop current_pair_loop();
/// Overrides the choice for this process (tests); an unsupported loop throws InvalidParameter.
void set_pair_loop(PairLoop loop);

}  // namespace soildem
