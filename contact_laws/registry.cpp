#include "registry.hpp"

#include <algorithm>
#include <cctype>

namespace soildem {

namespace {
std::string lower(std::string_view s) {
    std::string out(s);
    std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return std::tolower(c); });
    return out;
}
template <class Kind, std::size_t N>
Kind parse_kind(std::string_view text, const std::array<std::pair<const char*, Kind>, N>& table, const char* slot) {
    const std::string key = lower(text);
    std::string allowed;
    for (const auto& [name, kind] : table) {
        if (key == lower(name)) return kind;
        allowed += (allowed.empty() ? "" : "|") + std::string(name);
    }
    throw IncompatibleModel(std::string("unknown ") + slot + " law '" + std::string(text) + "' (allowed: " + allowed + ")");
}
constexpr std::array<std::pair<const char*, NormalKind>, 3> kNormal{
    {{"LSD", NormalKind::LSD}, {"HLS", NormalKind::HLS}, {"HSD", NormalKind::HSD}}};
constexpr std::array<std::pair<const char*, TangentialKind>, 4> kTangential{{{"none", TangentialKind::None},
                                                                             {"linear", TangentialKind::Linear},
                                                                             {"coulomb", TangentialKind::Coulomb},
                                                                             {"mindlin", TangentialKind::Mindlin}}};
constexpr std::array<std::pair<const char*, CohesionKind>, 4> kCohesion{{{"none", CohesionKind::None},
                                                                         {"constant", CohesionKind::Constant},
                                                                         {"linear", CohesionKind::Linear},
                                                                         {"JKR", CohesionKind::JKR}}};
constexpr std::array<std::pair<const char*, RollingKind>, 3> kRolling{
    {{"none", RollingKind::None}, {"A", RollingKind::A}, {"C", RollingKind::C}}};

template <class Kind, std::size_t N>
std::string_view name_of(Kind k, const std::array<std::pair<const char*, Kind>, N>& table) {
    for (const auto& [name, kind] : table)
        if (kind == k) return name;
    return "?";
}
}  // namespace

std::string_view to_string(NormalKind k) { return name_of(k, kNormal); }
std::string_view to_string(TangentialKind k) { return name_of(k, kTangential); }
std::string_view to_string(CohesionKind k) { return name_of(k, kCohesion); }
std::string_view to_string(RollingKind k) { return name_of(k, kRolling); }

std::string to_string(const ModelChoice& c) {
    std::string s = std::string(to_string(c.normal)) + "-" + std::string(to_string(c.tangential)) + "-" +
                    std::string(to_string(c.cohesion));
    if (c.rolling != RollingKind::None) s += "+rolling-" + std::string(to_string(c.rolling));
    return s;
}

std::string_view describe(NormalKind k) {
    switch (k) {
        case NormalKind::LSD: return "linear spring-dashpot";
        case NormalKind::HLS: return "hysteretic linear spring (Walton-Braun)";
        default: return "Hertzian spring-dashpot";
    }
}
std::string_view describe(TangentialKind k) {
    switch (k) {
        case TangentialKind::None: return "no friction";
        case TangentialKind::Linear: return "linear spring Coulomb limit";
        case TangentialKind::Coulomb: return "Coulomb limit";
        default: return "Mindlin-Deresiewicz";
    }
}
std::string_view describe(CohesionKind k) {
    switch (k) {
        case CohesionKind::None: return "no cohesion";
        case CohesionKind::Constant: return "constant force";
        case CohesionKind::Linear: return "linear cohesion";
        default: return "Johnson-Kendall-Roberts";
    }
}
std::string_view describe(RollingKind k) {
    switch (k) {
        case RollingKind::None: return "no rolling resistance";
        case RollingKind::A: return "type A constant moment";
        default: return "type C elastic-plastic spring";
    }
}

NormalKind parse_normal(std::string_view s) { return parse_kind(s, kNormal, "normal"); }
TangentialKind parse_tangential(std::string_view s) { return parse_kind(s, kTangential, "tangential"); }
CohesionKind parse_cohesion(std::string_view s) { return parse_kind(s, kCohesion, "cohesion"); }
RollingKind parse_rolling(std::string_view s) { return parse_kind(s, kRolling, "rolling"); }

const std::vector<PaperCombination>& paper_combinations() {
    static const std::vector<PaperCombination> table = [] {
        std::vector<PaperCombination> rows;
        // Table 2: normal i . tangential j . cohesion k, in the paper's order; the rules prune the rest.
        const NormalKind normals[] = {NormalKind::LSD, NormalKind::HLS, NormalKind::HSD};
        const TangentialKind tangentials[] = {TangentialKind::Linear, TangentialKind::Coulomb, TangentialKind::Mindlin};
        const CohesionKind cohesions[] = {CohesionKind::Constant, CohesionKind::Linear, CohesionKind::JKR};
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                for (int k = 0; k < 3; ++k) {
                    const ModelChoice c{normals[i], tangentials[j], cohesions[k], RollingKind::None};
                    if (broken_rule(c)) continue;
                    rows.push_back({std::to_string(i + 1) + "." + std::to_string(j + 1) + "." + std::to_string(k + 1),
                                    to_string(c), c});
                }
        return rows;
    }();
    return table;
}

const std::vector<CompatibilityRule>& compatibility_rules() {
    static const std::vector<CompatibilityRule> rules{
        {"Mindlin-Deresiewicz tangential requires the Hertzian normal model (HSD): its slip limit and stiffness "
         "follow the Hertz contact radius (seed Table 2)",
         [](const ModelChoice& c) { return c.tangential == TangentialKind::Mindlin && c.normal != NormalKind::HSD; }},
        {kJkrRequiresHertzRule,
         [](const ModelChoice& c) { return c.cohesion == CohesionKind::JKR && c.normal != NormalKind::HSD; }},
    };
    return rules;
}

std::optional<std::string> broken_rule(const ModelChoice& c) {
    for (const auto& rule : compatibility_rules())
        if (rule.violated(c)) return rule.text;
    return std::nullopt;
}

void check_compatible(const ModelChoice& c) {
    if (auto rule = broken_rule(c)) throw IncompatibleModel("combination " + to_string(c) + " refused: " + *rule);
}

std::string paper_id(const ModelChoice& c) {
    for (const auto& row : paper_combinations()) {
        ModelChoice plain = c;
        plain.rolling = RollingKind::None;
        if (row.choice == plain) return row.id;
    }
    return "";
}

ModelChoice parse_combination(std::string_view text, bool paper_only) {
    for (const auto& row : paper_combinations())
        if (text == row.id) return row.choice;
    // NAME or NAME+rolling-X
    std::string body(text), rolling = "none";
    if (auto plus = body.find("+rolling-"); plus != std::string::npos) {
        rolling = body.substr(plus + 9);
        body = body.substr(0, plus);
    }
    std::vector<std::string> parts;
    for (std::size_t start = 0;;) {
        const auto dash = body.find('-', start);
        parts.push_back(body.substr(start, dash - start));
        if (dash == std::string::npos) break;
        start = dash + 1;
    }
    if (parts.size() != 3)
        throw IncompatibleModel("combination '" + std::string(text) +
                                "' is neither a paper id (1.1.1 ... 3.3.3) nor NORMAL-TANGENTIAL-COHESION[+rolling-A|C]"
                                " (e.g. HSD-mindlin-JKR); see `soildem laws`");
    ModelChoice c{parse_normal(parts[0]), parse_tangential(parts[1]), parse_cohesion(parts[2]), parse_rolling(rolling)};
    check_compatible(c);
    if (paper_only && (c.tangential == TangentialKind::None || c.cohesion == CohesionKind::None))
        throw IncompatibleModel("combination '" + std::string(text) +
                                "' has an empty slot; the study runs the 17 combinations of Table 2 (see `soildem laws`)");
    return c;
}

}  // namespace soildem
