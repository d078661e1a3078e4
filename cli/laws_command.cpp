// `soildem laws [--json]`: the laws of each slot, the 17 combinations of the paper (Table 2), the compatibility
// rules and the contact parameters, all read from contact_laws/ (laws.hpp, parameters.cpp).
#include "commands.hpp"
#include "common.hpp"

#include <iomanip>
#include <iostream>
#include <memory>

namespace soildem::cli {

namespace {

json slot(const auto& laws) {
    json out = json::array();
    for (const LawInfo& l : laws) {
        json law{{"name", l.name}, {"description", l.description}, {"source", l.source},
                 {"table1", l.table1}, {"table2", l.table2}, {"hertzian", l.hertzian},
                 {"needs_hertzian_normal", l.needs_hertzian_normal}, {"replaces_elastic", l.replaces_elastic}};
        law["parameters"] = parameter_names(l);
        if (*l.strength) law["strength"] = l.strength;
        out.push_back(law);
    }
    return out;
}

json parameters_json() {
    json out = json::array();
    for (const auto& f : interaction_fields()) {
        json p{{"name", f.name}, {"unit", f.unit}, {"allowed", allowed_text(f)}, {"help", f.help},
               {"type", f.flag ? "boolean" : "number"}, {"read_by", laws_reading(f.name)}};
        const InteractionSpec defaults;
        if (f.flag) p["default"] = defaults.*(f.flag);
        else p["default"] = defaults.*(f.number);
        if (!f.grid.empty()) p["calibration_grid"] = f.grid;
        out.push_back(p);
    }
    return out;
}

json laws_json() {
    json j;
    j["normal"] = slot(slot_laws<Slot::Normal>);
    j["tangential"] = slot(slot_laws<Slot::Tangential>);
    j["cohesion"] = slot(slot_laws<Slot::Cohesion>);
    j["rolling"] = slot(slot_laws<Slot::Rolling>);
    j["combinations"] = json::array();
    for (const auto& row : paper_combinations()) j["combinations"].push_back({{"id", row.id}, {"name", row.name}});
    j["rules"] = compatibility_rules();
    j["parameters"] = parameters_json();
    return j;
}

void print_text(const json& j) {
    auto& out = std::cout;
    for (const char* s : {"normal", "tangential", "cohesion", "rolling"}) {
        out << s << " laws:\n";
        for (const auto& law : j[s]) {
            const std::string t1 = law["table1"];
            out << "  " << std::left << std::setw(10) << law["name"].get<std::string>() << std::setw(44)
                << law["description"].get<std::string>() << (t1.empty() ? "" : "Table 1: " + t1) << '\n';
        }
    }
    out << "combinations (" << j["combinations"].size() << ", paper Table 2; add +rolling-A|C to a name for rolling):\n";
    for (const auto& c : j["combinations"])
        out << "  " << std::left << std::setw(8) << c["id"].get<std::string>() << c["name"].get<std::string>() << '\n';
    out << "compatibility rules:\n";
    for (const auto& r : j["rules"]) out << "  - " << r.get<std::string>() << '\n';
    out << "not yet implemented from the seed's Table 1: 3.2 parallel bond (HMB), 3.4 EEPA, 3.5 hysteretic spring "
           "with adhesion, and 3.3 JKR on HLS\n";
    out << "contact parameters (JSON key; flag --key with dashes):\n";
    for (const auto& p : j["parameters"])
        out << "  " << std::left << std::setw(28) << p["name"].get<std::string>() << std::setw(34)
            << p["allowed"].get<std::string>() << p["help"].get<std::string>() << '\n';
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
