// The compiled protocols, spread over SOILDEM_PROTOCOL_PARTS files so they compile in parallel (set in
// repose/CMakeLists.txt). Part P compiles the compatible models whose position in the product of the law
// lists (registry.hpp, model_index) is P modulo the number of parts; repose.cpp asks each part in turn.
#pragma once

#include "repose.hpp"

#include <cstddef>

namespace soildem {

using ProtocolFn = ReposeResult (*)(const ReposeConfig&, const ProgressFn&, double dt);

/// The protocol of the model at `model_index` if part `Part` compiles it, else nullptr (instantiate_part.cpp).
template <int Part>
ProtocolFn protocol_part(std::size_t model_index);

}  // namespace soildem
