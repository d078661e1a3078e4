// The table from names to laws: the 17 combinations of the seed's Table 2, the compatibility rules, parsing
// of names ("HSD-mindlin-JKR") and ids ("3.3.3"), and the one place that turns a run-time choice into a
// compiled Combination type (`dispatch`). Nothing else in soildem switches on a law's name.
#pragma once

#include "combination.hpp"

#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace soildem {

enum class NormalKind { LSD, HLS, HSD };
enum class TangentialKind { None, Linear, Coulomb, Mindlin };
enum class CohesionKind { None, Constant, Linear, JKR };
enum class RollingKind { None, A, C };

struct ModelChoice {
    NormalKind normal = NormalKind::HSD;
    TangentialKind tangential = TangentialKind::Coulomb;
    CohesionKind cohesion = CohesionKind::JKR;
    RollingKind rolling = RollingKind::None;
    friend bool operator==(const ModelChoice&, const ModelChoice&) = default;
};

std::string_view to_string(NormalKind);
std::string_view to_string(TangentialKind);
std::string_view to_string(CohesionKind);
std::string_view to_string(RollingKind);
/// Full display name, e.g. "HSD-mindlin-JKR" or "HSD-mindlin-JKR+rolling-C".
std::string to_string(const ModelChoice&);

/// Long, human names ("Hertzian spring-dashpot").
std::string_view describe(NormalKind);
std::string_view describe(TangentialKind);
std::string_view describe(CohesionKind);
std::string_view describe(RollingKind);

NormalKind parse_normal(std::string_view);          ///< LSD | HLS | HSD (case-insensitive)
TangentialKind parse_tangential(std::string_view);  ///< none | linear | coulomb | mindlin
CohesionKind parse_cohesion(std::string_view);      ///< none | constant | linear | JKR
RollingKind parse_rolling(std::string_view);        ///< none | A | C

/// One row of Table 2.
struct PaperCombination {
    std::string id;    ///< "1.1.1" ... "3.3.3"
    std::string name;  ///< "LSD-linear-constant" ...
    ModelChoice choice;
};
const std::vector<PaperCombination>& paper_combinations();

/// A compatibility rule: text, and whether a choice breaks it.
struct CompatibilityRule {
    std::string text;
    bool (*violated)(const ModelChoice&);
};
const std::vector<CompatibilityRule>& compatibility_rules();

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

// ---- compile-time side: kind -> law type -------------------------------------------------------------
template <NormalKind> struct NormalLawOf;
template <> struct NormalLawOf<NormalKind::LSD> { using type = LinearSpringDashpot; };
template <> struct NormalLawOf<NormalKind::HLS> { using type = HystereticLinearSpring; };
template <> struct NormalLawOf<NormalKind::HSD> { using type = HertzSpringDashpot; };
template <TangentialKind> struct TangentialLawOf;
template <> struct TangentialLawOf<TangentialKind::None> { using type = NoFriction; };
template <> struct TangentialLawOf<TangentialKind::Linear> { using type = LinearSpringCoulomb; };
template <> struct TangentialLawOf<TangentialKind::Coulomb> { using type = CoulombLimit; };
template <> struct TangentialLawOf<TangentialKind::Mindlin> { using type = MindlinDeresiewicz; };
template <CohesionKind> struct CohesionLawOf;
template <> struct CohesionLawOf<CohesionKind::None> { using type = NoCohesion; };
template <> struct CohesionLawOf<CohesionKind::Constant> { using type = ConstantCohesion; };
template <> struct CohesionLawOf<CohesionKind::Linear> { using type = LinearCohesion; };
template <> struct CohesionLawOf<CohesionKind::JKR> { using type = JohnsonKendallRoberts; };
template <RollingKind> struct RollingLawOf;
template <> struct RollingLawOf<RollingKind::None> { using type = NoRolling; };
template <> struct RollingLawOf<RollingKind::A> { using type = ConstantMomentRolling; };
template <> struct RollingLawOf<RollingKind::C> { using type = ElasticPlasticRolling; };

/// The compatibility rules as a compile-time predicate, so incompatible combinations are never compiled.
template <NormalKind N, TangentialKind T, CohesionKind C>
inline constexpr bool compatible_v =
    N == NormalKind::HSD || (T != TangentialKind::Mindlin && C != CohesionKind::JKR);

template <NormalKind N, TangentialKind T, CohesionKind C, RollingKind R>
using CombinationOf = Combination<typename NormalLawOf<N>::type, typename TangentialLawOf<T>::type,
                                  typename CohesionLawOf<C>::type, typename RollingLawOf<R>::type>;

/// Calls `f.template operator()<Model>()` with the Combination type for `choice` (after checking the rules)
/// and returns its result. Instantiates `f` for every compatible combination of the four slots.
template <NormalKind N, class F>
decltype(auto) dispatch_normal(const ModelChoice& c, F&& f);

template <class F>
decltype(auto) dispatch(const ModelChoice& choice, F&& f) {
    check_compatible(choice);
    switch (choice.normal) {
        case NormalKind::LSD: return dispatch_normal<NormalKind::LSD>(choice, f);
        case NormalKind::HLS: return dispatch_normal<NormalKind::HLS>(choice, f);
        default: return dispatch_normal<NormalKind::HSD>(choice, f);
    }
}

namespace detail {
template <NormalKind N, TangentialKind T, CohesionKind C, class F>
decltype(auto) dispatch_rolling(const ModelChoice& c, F& f) {
    switch (c.rolling) {
        case RollingKind::None: return f.template operator()<CombinationOf<N, T, C, RollingKind::None>>();
        case RollingKind::A: return f.template operator()<CombinationOf<N, T, C, RollingKind::A>>();
        default: return f.template operator()<CombinationOf<N, T, C, RollingKind::C>>();
    }
}
template <NormalKind N, TangentialKind T, class F>
decltype(auto) dispatch_cohesion(const ModelChoice& c, F& f) {
    switch (c.cohesion) {
        case CohesionKind::None: return dispatch_rolling<N, T, CohesionKind::None>(c, f);
        case CohesionKind::Constant: return dispatch_rolling<N, T, CohesionKind::Constant>(c, f);
        case CohesionKind::Linear: return dispatch_rolling<N, T, CohesionKind::Linear>(c, f);
        default:
            if constexpr (compatible_v<N, T, CohesionKind::JKR>) return dispatch_rolling<N, T, CohesionKind::JKR>(c, f);
            else throw IncompatibleModel("unreachable: rule check passed an incompatible model");
    }
}
}  // namespace detail

template <NormalKind N, class F>
decltype(auto) dispatch_normal(const ModelChoice& c, F&& f) {
    switch (c.tangential) {
        case TangentialKind::None: return detail::dispatch_cohesion<N, TangentialKind::None>(c, f);
        case TangentialKind::Linear: return detail::dispatch_cohesion<N, TangentialKind::Linear>(c, f);
        case TangentialKind::Coulomb: return detail::dispatch_cohesion<N, TangentialKind::Coulomb>(c, f);
        default:
            if constexpr (compatible_v<N, TangentialKind::Mindlin, CohesionKind::None>)
                return detail::dispatch_cohesion<N, TangentialKind::Mindlin>(c, f);
            else throw IncompatibleModel("unreachable: rule check passed an incompatible model");
    }
}

}  // namespace soildem
