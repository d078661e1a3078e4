// `soildem laws [--json]`: the laws of each slot, the 17 combinations of the paper (Table 2) and the
// compatibility rules, all read from contact_laws/registry.
#include "commands.hpp"
#include "common.hpp"

#include <iomanip>
#include <iostream>
#include <memory>

namespace soildem::cli {

namespace {

template <class Kind>
json slot(std::initializer_list<Kind> kinds) {
    json out = json::array();
    for (Kind k : kinds) out.push_back({{"name", std::string(to_string(k))}, {"description", std::string(describe(k))}});
    return out;
}

json laws_json() {
    json j;
    j["normal"] = slot({NormalKind::LSD, NormalKind::HLS, NormalKind::HSD});
    j["tangential"] = slot({TangentialKind::None, TangentialKind::Linear, TangentialKind::Coulomb, TangentialKind::Mindlin});
    j["cohesion"] = slot({CohesionKind::None, CohesionKind::Constant, CohesionKind::Linear, CohesionKind::JKR});
    j["rolling"] = slot({RollingKind::None, RollingKind::A, RollingKind::C});
    j["combinations"] = json::array();
    for (const auto& row : paper_combinations()) j["combinations"].push_back({{"id", row.id}, {"name", row.name}});
    j["rules"] = json::array();
    for (const auto& rule : compatibility_rules()) j["rules"].push_back(rule.text);
    return j;
}

void print_text(const json& j) {
    auto& out = std::cout;
    for (const char* s : {"normal", "tangential", "cohesion", "rolling"}) {
        out << s << " laws:\n";
        for (const auto& law : j[s])
            out << "  " << std::left << std::setw(10) << law["name"].get<std::string>() << law["description"].get<std::string>()
                << '\n';
    }
    out << "combinations (" << j["combinations"].size() << ", paper Table 2; add +rolling-A|C to a name for rolling):\n";
    for (const auto& c : j["combinations"])
        out << "  " << std::left << std::setw(8) << c["id"].get<std::string>() << c["name"].get<std::string>() << '\n';
    out << "compatibility rules:\n";
    for (const auto& r : j["rules"]) out << "  - " << r.get<std::string>() << '\n';
}

}  // namespace

void add_laws_command(CLI::App& app) {
    auto* cmd = app.add_subcommand("laws", "List the contact laws, the 17 paper combinations and the compatibility rules");
    auto as_json = std::make_shared<bool>(false);
    cmd->add_flag("--json", *as_json, "print one JSON object");
    cmd->callback([as_json] {
        const json j = laws_json();
        if (*as_json) print_json(j);
        else print_text(j);
    });
}

}  // namespace soildem::cli
