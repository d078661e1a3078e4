// One part of the compiled protocols (protocol_parts.hpp). CMake compiles this file once per part, each time
// with its own SOILDEM_PROTOCOL_PART; the models come from the law lists, so a new law needs no line here.
#include "protocol.hpp"
#include "protocol_parts.hpp"

#include <array>
#include <utility>

namespace soildem {

namespace {
#ifdef SOILDEM_ONLY_MODELS
/// Whether "normal-tangential-cohesion-rolling" (the laws' names) is one of the ','-separated names.
constexpr bool listed(const char* list, const char* const (&laws)[4]) {
    for (const char* p = list; *p;) {
        const char* q = p;
        bool same = true;
        for (int k = 0; k < 4 && same; ++k) {
            const char* n = laws[k];
            while (*n && *q == *n) ++n, ++q;
            same = *n == 0 && (k == 3 ? (*q == ',' || *q == 0) : *q == '-');
            if (same && k < 3) ++q;
        }
        if (same) return true;
        while (*p && *p != ',') ++p;
        if (*p) ++p;
    }
    return false;
}
template <std::size_t I>
constexpr bool selected() {
    constexpr const char* laws[4] = {detail::NormalAt<I>::info.name, detail::TangentialAt<I>::info.name,
                                     detail::CohesionAt<I>::info.name, detail::RollingAt<I>::info.name};
    return listed(SOILDEM_ONLY_MODELS, laws);
}
#else
template <std::size_t I>
constexpr bool selected() { return true; }
#endif

template <std::size_t I>
constexpr ProtocolFn entry() {
    if constexpr (model_compatible_v<I> && I % SOILDEM_PROTOCOL_PARTS == SOILDEM_PROTOCOL_PART && selected<I>())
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
