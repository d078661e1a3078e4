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

std::string hertz_rule_text(const LawInfo& law) {
    std::string hertzian;
    for (const LawInfo& n : slot_laws<Slot::Normal>)
        if (n.hertzian) hertzian += (hertzian.empty() ? "" : " or ") + std::string(n.name);
    return std::string(law.description) + " (" + law.name + ") " + slot_name(law.slot) +
           " requires the Hertzian normal model (" + hertzian + "): " + law.why +
           (law.table2 ? " (seed Table 2)" : " (seed Table 1)");
}

std::vector<std::string> compatibility_rules() {
    std::vector<std::string> rules;
    for (const LawInfo& law : slot_laws<Slot::Tangential>)
        if (law.needs_hertzian_normal) rules.push_back(hertz_rule_text(law));
    for (const LawInfo& law : slot_laws<Slot::Cohesion>)
        if (law.needs_hertzian_normal) rules.push_back(hertz_rule_text(law));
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
        if (breaks_hertz_rule(info(c.normal), *law)) return hertz_rule_text(*law);
    return std::nullopt;
}

void check_compatible(const ModelChoice& c) {
    if (auto rule = broken_rule(c)) throw IncompatibleModel("combination " + to_string(c) + " refused: " + *rule);
}

const std::vector<PaperCombination>& paper_combinations() {
    static const std::vector<PaperCombination> table = [] {
        // Table 2: normal i . tangential j . cohesion k in list order (laws.hpp); the rules prune the rest.
        std::vector<PaperCombination> rows;
        for (std::uint8_t i = 0; i < NormalLaws::size; ++i)
            for (std::uint8_t j = 0; j < TangentialLaws::size; ++j)
                for (std::uint8_t k = 0; k < CohesionLaws::size; ++k) {
                    const ModelChoice c{NormalId{i}, TangentialId{j}, CohesionId{k}, law_id<NoRolling>};
                    const LawInfo &n = info(c.normal), &t = info(c.tangential), &a = info(c.cohesion);
                    if (!n.table2 || !t.table2 || !a.table2 || broken_rule(c)) continue;
                    rows.push_back({std::to_string(i + 1) + "." + std::to_string(j) + "." + std::to_string(k),
                                    to_string(c), c});
                }
        return rows;
    }();
    return table;
}

std::string paper_id(const ModelChoice& c) {
    ModelChoice plain = c;
    plain.rolling = law_id<NoRolling>;
    for (const auto& row : paper_combinations())
        if (row.choice == plain) return row.id;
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
    const ModelChoice c{parse_law<Slot::Normal>(parts[0]), parse_law<Slot::Tangential>(parts[1]),
                        parse_law<Slot::Cohesion>(parts[2]), parse_law<Slot::Rolling>(rolling)};
    check_compatible(c);
    if (paper_only && (info(c.tangential).is_none || info(c.cohesion).is_none))
        throw IncompatibleModel("combination '" + std::string(text) +
                                "' has an empty slot; the study runs the 17 combinations of Table 2 (see `soildem laws`)");
    return c;
}

}  // namespace soildem
