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
                 {"table1", l.table1}, {"table2", l.table2}, {"replaces_normal", l.replaces_normal}};
        if (l.slot == Slot::Normal) law["hertzian"] = is_hertzian(l);
        json needs = json::array();
        for (const LawInfo& n : slot_laws<Slot::Normal>)
            if (l.needs && !breaks_normal_rule(n, l)) needs.push_back(n.name);
        if (l.needs) law["needs_normal"] = needs;
        law["parameters"] = parameter_names(l);
        if (*l.strength) law["strength"] = l.strength;
        out.push_back(law);
    }
    return out;
}

/// The seed's Table 1 (Mudarisov et al. 2025): its sections, to say which soildem implements and which not.
struct Table1Row {
    const char* section;
    const char* model;
};
constexpr Table1Row kTable1[] = {
    {"1.1", "linear spring-dashpot"}, {"1.2", "hysteretic linear spring"}, {"1.3", "Hertzian spring-dashpot"},
    {"2.1", "linear spring Coulomb limit"}, {"2.2", "Coulomb limit"}, {"2.3", "Mindlin-Deresiewicz"},
    {"3.1", "linear cohesion"}, {"3.2", "parallel bond (HMB)"}, {"3.3", "JKR"}, {"3.4", "EEPA"},
    {"3.5", "hysteretic spring with adhesion and cohesion"}};

json table1_json() {
    json out = json::array();
    for (const auto& row : kTable1) {
        std::string law;
        const auto scan = [&](const auto& list) {
            for (const LawInfo& l : list)
                if (std::string(l.table1) == row.section) law = l.name;
        };
        scan(slot_laws<Slot::Normal>);
        scan(slot_laws<Slot::Tangential>);
        scan(slot_laws<Slot::Cohesion>);
        json r{{"section", row.section}, {"model", row.model}};
        if (law.empty()) r["implemented"] = false;
        else r["law"] = law, r["implemented"] = true;
        out.push_back(r);
    }
    return out;
}

json combinations_json(const std::vector<PaperCombination>& rows, bool table2) {
    json out = json::array();
    for (const auto& row : rows) {
        json c{{"id", row.id}, {"name", row.name}, {"table2", table2}};
        c["table1"] = {info(row.choice.normal).table1, info(row.choice.tangential).table1, info(row.choice.cohesion).table1};
        out.push_back(c);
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
    j["combinations"] = combinations_json(paper_combinations(), true);
    j["beyond_table2"] = combinations_json(table1_combinations(), false);
    j["table1"] = table1_json();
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
    const auto sections = [](const json& c) {
        std::string s;
        for (const auto& t : c["table1"]) {
            const std::string v = t;
            s += (s.empty() ? "" : " + ") + (v.empty() ? std::string("Table 2 only") : v);
        }
        return s;
    };
    for (const auto& c : j["combinations"])
        out << "  " << std::left << std::setw(8) << c["id"].get<std::string>() << std::setw(28)
            << c["name"].get<std::string>() << "Table 1: " << sections(c) << '\n';
    out << "combinations the seed's Table 1 allows beyond Table 2 (" << j["beyond_table2"].size() << "):\n";
    for (const auto& c : j["beyond_table2"])
        out << "  " << std::left << std::setw(8) << c["id"].get<std::string>() << std::setw(28)
            << c["name"].get<std::string>() << "Table 1: " << sections(c) << '\n';
    out << "compatibility rules:\n";
    for (const auto& r : j["rules"]) out << "  - " << r.get<std::string>() << '\n';
    std::string missing;
    for (const auto& r : j["table1"])
        if (!r["implemented"].get<bool>())
            missing += (missing.empty() ? "" : ", ") + r["section"].get<std::string>() + " " + r["model"].get<std::string>();
    if (!missing.empty()) out << "not yet implemented from the seed's Table 1: " << missing << '\n';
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
