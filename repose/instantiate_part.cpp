// One part of the compiled protocols (protocol_parts.hpp). CMake compiles this file once per part, each time
// with its own SOILDEM_PROTOCOL_PART; the models come from the law lists, so a new law needs no line here.
#include "protocol.hpp"
#include "protocol_parts.hpp"

#include <array>
#include <utility>

namespace soildem {

namespace {
template <std::size_t I>
constexpr ProtocolFn entry() {
    if constexpr (model_compatible_v<I> && I % SOILDEM_PROTOCOL_PARTS == SOILDEM_PROTOCOL_PART)
        return &run_protocol<ModelAt<I>>;
    else
        return nullptr;
}
template <std::size_t... I>
constexpr std::array<ProtocolFn, sizeof...(I)> part_table(std::index_sequence<I...>) {
    return {entry<I>()...};
}
}  // namespace

template <int Part>
ProtocolFn protocol_part(std::size_t model_index) {
    static constexpr auto table = part_table(std::make_index_sequence<kModelCount>{});
    return table[model_index];
}
template ProtocolFn protocol_part<SOILDEM_PROTOCOL_PART>(std::size_t);

}  // namespace soildem
