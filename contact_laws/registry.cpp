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
const char* slot_name(Slot s) {
    switch (s) {
        case Slot::Normal: return "normal";
        case Slot::Tangential: return "tangential";
        case Slot::Cohesion: return "cohesion";
        case Slot::Rolling: return "rolling";
        default: return "added";
    }
}
}  // namespace

template <Slot S>
LawId<S> parse_law(std::string_view text) {
    const std::string key = lower(text);
    std::string allowed;
    for (std::size_t i = 0; i < slot_laws<S>.size(); ++i) {
        if (key == lower(slot_laws<S>[i].name)) return LawId<S>{static_cast<std::uint8_t>(i)};
        allowed += (allowed.empty() ? "" : "|") + std::string(slot_laws<S>[i].name);
    }
    throw IncompatibleModel(std::string("unknown ") + slot_name(S) + " law '" + std::string(text) + "' (allowed: " +
                            allowed + ")");
}
template NormalId parse_law<Slot::Normal>(std::string_view);
template TangentialId parse_law<Slot::Tangential>(std::string_view);
template CohesionId parse_law<Slot::Cohesion>(std::string_view);
template RollingId parse_law<Slot::Rolling>(std::string_view);

std::string normal_rule_text(const LawInfo& law) {
    std::string families, names;
    for (auto [bit, word] : {std::pair{kLinearFamily, "linear"}, {kHystereticFamily, "hysteretic"}, {kHertzianFamily, "Hertzian"}})
        if (law.needs & bit) families += (families.empty() ? "" : " or ") + std::string(word);
    for (const LawInfo& n : slot_laws<Slot::Normal>)
        if (!breaks_normal_rule(n, law)) names += (names.empty() ? "" : " or ") + std::string(n.name);
    return std::string(law.description) + " (" + law.name + ") " + slot_name(law.slot) + " requires the " + families +
           " normal model (" + names + "): " + law.why + (law.table2 ? " (seed Table 2)" : " (seed Table 1)");
}

std::vector<std::string> compatibility_rules() {
    std::vector<std::string> rules;
    for (const LawInfo& law : slot_laws<Slot::Tangential>)
        if (law.needs) rules.push_back(normal_rule_text(law));
    for (const LawInfo& law : slot_laws<Slot::Cohesion>)
        if (law.needs) rules.push_back(normal_rule_text(law));
    return rules;
}

std::string to_string(const ModelChoice& c) {
    std::string s = std::string(to_string(c.normal)) + "-" + std::string(to_string(c.tangential)) + "-" +
                    std::string(to_string(c.cohesion));
    if (!info(c.rolling).is_none) s += "+rolling-" + std::string(to_string(c.rolling));
    return s;
}

std::optional<std::string> broken_rule(const ModelChoice& c) {
    for (const LawInfo* law : {&info(c.tangential), &info(c.cohesion)})
        if (breaks_normal_rule(info(c.normal), *law)) return normal_rule_text(*law);
    return std::nullopt;
}

void check_compatible(const ModelChoice& c) {
    if (auto rule = broken_rule(c)) throw IncompatibleModel("combination " + to_string(c) + " refused: " + *rule);
}

namespace {
/// Whether Table 2 pairs `law` with the normal law `normal` (JKR: only with HSD, though Table 1 allows HLS).
bool in_table2(const LawInfo& normal, const LawInfo& law) {
    return law.table2 && (!law.table2_needs || (law.table2_needs & normal.family));
}

/// Every compatible choice of laws, no slot empty and no rolling, whose laws all pass `keep`: normal i .
/// tangential j . cohesion k in list order (laws.hpp), the rules pruning the rest.
template <class Keep>
std::vector<PaperCombination> combinations_where(Keep keep) {
    std::vector<PaperCombination> rows;
    for (std::uint8_t i = 0; i < NormalLaws::size; ++i)
        for (std::uint8_t j = 1; j < TangentialLaws::size; ++j)
            for (std::uint8_t k = 1; k < CohesionLaws::size; ++k) {
                const ModelChoice c{NormalId{i}, TangentialId{j}, CohesionId{k}, law_id<NoRolling>};
                if (broken_rule(c) || !keep(info(c.normal), info(c.tangential), info(c.cohesion))) continue;
                rows.push_back({std::to_string(i + 1) + "." + std::to_string(j) + "." + std::to_string(k), to_string(c), c});
            }
    return rows;
}
}  // namespace

const std::vector<PaperCombination>& paper_combinations() {
    static const std::vector<PaperCombination> table = combinations_where([](const LawInfo& n, const LawInfo& t, const LawInfo& a) {
        return n.table2 && in_table2(n, t) && in_table2(n, a);
    });
    return table;
}

const std::vector<PaperCombination>& table1_combinations() {
    static const std::vector<PaperCombination> table = combinations_where([](const LawInfo& n, const LawInfo& t, const LawInfo& a) {
        const bool in_table1 = *n.table1 && *t.table1 && (*a.table1 || a.table2);
        return in_table1 && !(n.table2 && in_table2(n, t) && in_table2(n, a));
    });
    return table;
}

namespace {
// The id of the row of `lists` that holds c, rolling aside (no row names a rolling law); "" if none does.
template <class... Lists>
std::string id_in(const ModelChoice& c, const Lists&... lists) {
    ModelChoice plain = c;
    plain.rolling = law_id<NoRolling>;
    for (const auto* list : {&lists...})
        for (const auto& row : *list)
            if (row.choice == plain) return row.id;
    return "";
}
}  // namespace

std::string combination_id(const ModelChoice& c) { return id_in(c, paper_combinations(), table1_combinations()); }

std::string paper_id(const ModelChoice& c) { return id_in(c, paper_combinations()); }

ModelChoice parse_combination(std::string_view text, bool paper_only) {
    for (const auto* list : {&paper_combinations(), &table1_combinations()})
        for (const auto& row : *list)
            if (text == row.id) return row.choice;
    // NAME or NAME+rolling-X
    std::string body(text), rolling = "none";
    if (auto plus = body.find("+rolling-"); plus != std::string::npos) {
        rolling = body.substr(plus + 9);
        body = body.substr(0, plus);
    }
    // NORMAL-TANGENTIAL-COHESION: no normal or tangential name has a dash, a cohesion name may ("HSCM-adhesion")
    std::vector<std::string> parts;
    for (std::size_t start = 0;;) {
        const auto dash = parts.size() < 2 ? body.find('-', start) : std::string::npos;
        parts.push_back(body.substr(start, dash - start));
        if (dash == std::string::npos) break;
        start = dash + 1;
    }
    if (parts.size() != 3)
        throw IncompatibleModel("combination '" + std::string(text) +
                                "' is neither a combination id (1.1.1 ... 3.3.3, and those beyond Table 2) nor NORMAL-TANGENTIAL-COHESION[+rolling-A|C]"
                                " (e.g. HSD-mindlin-JKR); see `soildem laws`");
    const ModelChoice c{parse_law<Slot::Normal>(parts[0]), parse_law<Slot::Tangential>(parts[1]),
                        parse_law<Slot::Cohesion>(parts[2]), parse_law<Slot::Rolling>(rolling)};
    check_compatible(c);
    if (paper_only && (info(c.tangential).is_none || info(c.cohesion).is_none))
        throw IncompatibleModel("combination '" + std::string(text) +
                                "' has an empty slot; the study runs the 17 combinations of Table 2 (see `soildem laws`)");
    return c;
}

}  // namespace soildem
