// Run-time choices of laws, read from the lists in laws.hpp: ids, names, the compatibility rules (derived from
// the laws' traits), the combinations of the seed's Table 2, parsing of names ("HSD-mindlin-JKR") and ids
// ("3.3.3"), and `dispatch`, the one place a run-time choice becomes a compiled Combination type.
#pragma once

#include "combination.hpp"
#include "laws.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>

namespace soildem {

template <Slot> struct SlotLaws;
template <> struct SlotLaws<Slot::Normal> { using type = NormalLaws; };
template <> struct SlotLaws<Slot::Tangential> { using type = TangentialLaws; };
template <> struct SlotLaws<Slot::Cohesion> { using type = CohesionLaws; };
template <> struct SlotLaws<Slot::Rolling> { using type = RollingLaws; };

/// A law chosen at run time: its position in its slot's list.
template <Slot S>
struct LawId {
    std::uint8_t index = 0;
    friend constexpr bool operator==(LawId, LawId) = default;
};
using NormalId = LawId<Slot::Normal>;
using TangentialId = LawId<Slot::Tangential>;
using CohesionId = LawId<Slot::Cohesion>;
using RollingId = LawId<Slot::Rolling>;

namespace detail {
template <class Law, class... Laws>
constexpr std::size_t index_in(LawList<Laws...>) {
    std::size_t i = 0, found = sizeof...(Laws);
    ((std::is_same_v<Law, Laws> ? found = i : ++i), ...);
    return found;
}
template <std::size_t I, class List> struct LawAt;
template <std::size_t I, class... Laws> struct LawAt<I, LawList<Laws...>> {
    using type = std::tuple_element_t<I, std::tuple<Laws...>>;
};
template <class... Laws>
constexpr auto infos_of(LawList<Laws...>) { return std::array<LawInfo, sizeof...(Laws)>{Laws::info...}; }
}  // namespace detail

/// The id of a law type, e.g. law_id<HertzSpringDashpot>.
template <class Law>
inline constexpr LawId<Law::info.slot> law_id{
    static_cast<std::uint8_t>(detail::index_in<Law>(typename SlotLaws<Law::info.slot>::type{}))};

/// Every law of a slot, in list order.
template <Slot S>
inline constexpr auto slot_laws = detail::infos_of(typename SlotLaws<S>::type{});

template <Slot S>
constexpr const LawInfo& info(LawId<S> id) { return slot_laws<S>[id.index]; }
template <Slot S>
std::string_view to_string(LawId<S> id) { return info(id).name; }

/// A law by name (case-insensitive); throws IncompatibleModel listing the slot's names.
template <Slot S> LawId<S> parse_law(std::string_view name);

struct ModelChoice {
    NormalId normal = law_id<HertzSpringDashpot>;
    TangentialId tangential = law_id<CoulombLimit>;
    CohesionId cohesion = law_id<JohnsonKendallRoberts>;
    RollingId rolling = law_id<NoRolling>;
    friend bool operator==(const ModelChoice&, const ModelChoice&) = default;
};

/// Full display name, e.g. "HSD-mindlin-JKR" or "HSD-mindlin-JKR+rolling-C".
std::string to_string(const ModelChoice&);

/// One row of Table 2.
struct PaperCombination {
    std::string id;    ///< "1.1.1" ... "3.3.3"
    std::string name;  ///< "LSD-linear-constant" ...
    ModelChoice choice;
};
/// The combinations of Table 2: every compatible choice of the Table 2 laws, none slot empty, no rolling.
const std::vector<PaperCombination>& paper_combinations();

/// The combinations the seed's Table 1 allows beyond Table 2 (JKR on HLS, EEPA, HSCM-adhesion, ...): every
/// compatible choice of Table 1 laws, none slot empty, no rolling, that Table 2 does not list; ids in the same
/// scheme (cohesion digits 4 bond, 5 EEPA, 6 HSCM-adhesion: the position in laws.hpp).
const std::vector<PaperCombination>& table1_combinations();

/// The id of a choice without rolling ("3.2.3", "2.2.4"), or "" if it is in neither table.
std::string combination_id(const ModelChoice&);

/// The text of every compatibility rule (one per law with a requirement), as refusals quote it.
std::vector<std::string> compatibility_rules();

/// Thrown for an unknown name or a choice that breaks a rule; the message names the rule.
struct IncompatibleModel : std::invalid_argument {
    using std::invalid_argument::invalid_argument;
};

/// The first rule the choice breaks, if any.
std::optional<std::string> broken_rule(const ModelChoice&);
/// Throws IncompatibleModel naming the rule.
void check_compatible(const ModelChoice&);

/// Parses a paper name ("HSD-coulomb-JKR", case-insensitive) or id ("3.2.3"); checks the rules.
/// `paper_only`: refuse "none" slots (the repose study uses the 17 combinations and their rolling variants).
ModelChoice parse_combination(std::string_view, bool paper_only = false);

/// The paper's id of a choice without rolling ("3.2.3"), or "" if it is not one of the 17.
std::string paper_id(const ModelChoice&);

// ---- compile-time side: every choice is a position in the product of the four lists -------------------
inline constexpr std::size_t kModelCount =
    NormalLaws::size * TangentialLaws::size * CohesionLaws::size * RollingLaws::size;

constexpr std::size_t model_index(const ModelChoice& c) {
    return ((c.normal.index * TangentialLaws::size + c.tangential.index) * CohesionLaws::size + c.cohesion.index) *
               RollingLaws::size + c.rolling.index;
}

namespace detail {
template <std::size_t I> using NormalAt = typename LawAt<I / (RollingLaws::size * CohesionLaws::size * TangentialLaws::size), NormalLaws>::type;
template <std::size_t I> using TangentialAt = typename LawAt<I / (RollingLaws::size * CohesionLaws::size) % TangentialLaws::size, TangentialLaws>::type;
template <std::size_t I> using CohesionAt = typename LawAt<I / RollingLaws::size % CohesionLaws::size, CohesionLaws>::type;
template <std::size_t I> using RollingAt = typename LawAt<I % RollingLaws::size, RollingLaws>::type;
}  // namespace detail

/// The Combination type at position I of the product (normal slowest, rolling fastest).
template <std::size_t I>
using ModelAt = Combination<detail::NormalAt<I>, detail::TangentialAt<I>, detail::CohesionAt<I>, detail::RollingAt<I>>;

/// Whether the model at position I obeys the rules (the others are never compiled).
template <std::size_t I>
inline constexpr bool model_compatible_v =
    compatible(detail::NormalAt<I>::info, detail::TangentialAt<I>::info, detail::CohesionAt<I>::info);

namespace detail {
template <class Model, class R, class F>
R call_model(F& f) { return f.template operator()<Model>(); }
template <class R, class F>
R refuse_model(F&) { throw IncompatibleModel("unreachable: rule check passed an incompatible model"); }
template <std::size_t I, class R, class F>
constexpr R (*model_entry())(F&) {
    if constexpr (model_compatible_v<I>) return &call_model<ModelAt<I>, R, F>;
    else return &refuse_model<R, F>;
}
template <class R, class F, std::size_t... I>
R dispatch_index(std::size_t index, F& f, std::index_sequence<I...>) {
    static constexpr R (*table[])(F&) = {model_entry<I, R, F>()...};
    return table[index](f);
}
}  // namespace detail

/// Calls `f.template operator()<Model>()` with the Combination type for `choice` (after checking the rules)
/// and returns its result. Instantiates `f` for every compatible combination of the four slots.
template <class F>
decltype(auto) dispatch(const ModelChoice& choice, F&& f) {
    check_compatible(choice);
    using R = decltype(f.template operator()<ModelAt<0>>());
    return detail::dispatch_index<R>(model_index(choice), f, std::make_index_sequence<kModelCount>{});
}

}  // namespace soildem
