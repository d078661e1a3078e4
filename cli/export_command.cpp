// `soildem export`: a soildem case as a LAMMPS or LIGGGHTS input deck (repose/lammps_export.hpp,
// repose/liggghts_export.hpp), law by law.
//   export collision --engine lammps|liggghts --out DIR [collide's flags]   the two-body collision `collide` runs
//   export repose --engine lammps --out DIR [--config F] [--combo C] [--seed S] [--packing RUN.h5]
//   export table [--json]                                          what maps, how, and what is refused
// A deck whose laws map only approximately is written with --approximate alone; its differences are printed.
#ifdef SOILDEM_HAVE_REPOSE

#include "commands.hpp"
#include "common.hpp"

#include "repose/lammps_export.hpp"
#include "repose/liggghts_export.hpp"
#include "repose/repose.hpp"

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

namespace soildem::cli {

namespace {

struct ExportOptions {
    std::string engine = "lammps", out;
    bool approximate = false, json = false;
};

CLI::App* add_common(CLI::App* cmd, ExportOptions& o) {
    cmd->add_option("--engine", o.engine, "the engine to write for: lammps (29Sep2021) or liggghts (3.8.0)")
        ->check(CLI::IsMember({"lammps", "liggghts"}))->capture_default_str();
    cmd->add_option("--out", o.out, "the folder to write in.lammps or in.liggghts (and packing.data, meshes) and export.json to")->required();
    cmd->add_flag("--approximate", o.approximate, "write the deck even where a law maps only approximately (the differences are listed)");
    cmd->add_flag("--json", o.json, "print export.json's content as JSON only");
    return cmd;
}

/// Refuses an approximate deck unless --approximate was given, listing what differs.
void check_exact(const ExportOptions& o, const PeerDeck& deck) {
    if (deck.differences.empty() || o.approximate) return;
    std::string list;
    for (const std::string& d : deck.differences) list += (list.empty() ? "" : "; ") + d;
    throw ExportRefused("the case maps to " + o.engine + " only approximately (" + list + "): pass --approximate to write it");
}

/// Writes the deck's files into the folder (each atomically; export.json last, so its presence means complete).
void write_deck(const ExportOptions& o, PeerDeck deck, const std::string& data_name) {
    check_exact(o, deck);
    std::filesystem::create_directories(o.out);
    const std::filesystem::path dir(o.out);
    if (!data_name.empty()) write_file_atomically((dir / data_name).string(), deck.data);
    for (const auto& [name, text] : deck.files) write_file_atomically((dir / name).string(), text);
    const std::string input = o.engine == "lammps" ? "in.lammps" : "in.liggghts";
    write_file_atomically((dir / input).string(), deck.input);
    write_file_atomically((dir / "export.json").string(), deck.meta.dump(2) + "\n");
    if (o.json) {
        print_json(deck.meta);
        return;
    }
    const std::string exe = o.engine == "lammps" ? "lmp" : "liggghts";
    std::cout << "wrote " << (dir / input).string() << (data_name.empty() ? "" : " and " + (dir / data_name).string())
              << "\nrun: cd " << o.out << " && " << exe << " -in " << input << "   (or mpirun -np 2 " << exe << " -in " << input << ")\n";
    std::cout << (deck.differences.empty() ? "exact: every law maps to its " + o.engine + " counterpart\n" : "differs from soildem:\n");
    for (const std::string& d : deck.differences) std::cout << "  - " << d << "\n";
}

void export_collision(const ExportOptions& o, ContactOptions& contact) {
    const ContactSetup c = contact.resolve();
    if (c.second && (c.second->material.young != c.first.material.young || c.second->material.poisson != c.first.material.poisson ||
                     c.second->material.density != c.first.material.density))
        throw ExportRefused("export writes one particle material: young2, poisson2 and density2 must equal young, poisson, density");
    // soildem's own run gives the step, the run length and the figures the LAMMPS run is compared with
    TwoBodySetup setup = collision_setup(c.model, c.spec, c.first, c.second, c.v_normal, c.v_tangential, c.spin);
    setup.wall = c.wall;
    setup.dt = c.dt;
    const TwoBodyResult r = run_two_body(setup);
    CollisionCase k{c.model, c.spec, c.first.material, c.first.radius, c.second ? c.second->radius : 0.0, c.wall,
                    c.v_normal, c.v_tangential, c.spin, r.dt, r.steps + r.steps / 10 + 100};
    PeerDeck deck = o.engine == "lammps" ? lammps_collision_deck(k) : liggghts_collision_deck(k);
    deck.meta["soildem"] = {{"contact_time_s", r.contact_time}, {"restitution", r.restitution},
                            {"tangential_restitution", r.tangential_restitution}, {"rebound_spin_rad_s", r.rebound_spin},
                            {"max_overlap_m", r.max_overlap}, {"stuck", r.stuck}};
    write_deck(o, std::move(deck), "");
}

struct ReposeExport {
    std::string config, combo, packing;
    std::optional<unsigned long> seed;
    double presettle = 0.02;
};

void export_repose(const ExportOptions& o, const ReposeExport& e) {
    ReposeConfig cfg;
    if (!e.config.empty()) cfg = load_config(e.config);
    set_combination(cfg, e.combo);
    if (e.seed) cfg.seed = *e.seed;
    cfg = resolve_law_values(cfg);
    validate(cfg);
    require(e.presettle >= 0 && e.presettle <= 1, "presettle", e.presettle, "[0, 1] s");
    std::vector<Vec3> position;
    std::vector<double> radius;
    double dt = cfg.numerics.dt > 0 ? cfg.numerics.dt : automatic_time_step(cfg);
    auto deck_of = [&](const std::vector<Vec3>& x, const std::vector<double>& r) {
        return o.engine == "lammps" ? lammps_repose_deck(cfg, x, r, dt, e.presettle) : liggghts_repose_deck(cfg, x, r, dt, e.presettle);
    };
    if (!o.approximate) {  // a refusal before the fill is run: the laws' mapping does not depend on the packing
        const double r = 0.5 * cfg.geometry.particle_diameter;
        check_exact(o, deck_of({Vec3(0, 0, r)}, {r}));
    }
    if (!e.packing.empty()) {
        ParticleSnapshot p = read_particles_hdf5(e.packing, "fill");
        position = std::move(p.position);
        radius = std::move(p.radius);
    } else {  // soildem's own fill for this configuration and seed (the benchmark case stops right after it)
        ReposeConfig fill = cfg;
        fill.numerics.benchmark_steps = 1;
        fill.numerics.progress = false;
        const ReposeResult r = run_repose(fill);
        position = r.fill_position;
        radius = r.fill_radius;
        dt = r.dt;
    }
    PeerDeck deck = deck_of(position, radius);
    deck.meta["packing"] = e.packing.empty() ? "soildem's fill, seed " + std::to_string(cfg.seed) : e.packing;
    write_deck(o, std::move(deck), "packing.data");
}

}  // namespace

void add_export_command(CLI::App& app) {
    CLI::App* cmd = app.add_subcommand("export", "Write a soildem case as an input deck for another engine (LAMMPS, LIGGGHTS), law by law");
    cmd->require_subcommand(1);

    auto co = std::make_shared<ExportOptions>();
    auto contact = std::make_shared<ContactOptions>();
    CLI::App* collision = add_common(cmd->add_subcommand("collision", "the two-body collision of `soildem collide` (same flags)"), *co);
    contact->add_to(collision, ContactOptions::Kinematics::Collision);
    collision->callback([co, contact] { export_collision(*co, *contact); });

    auto ro = std::make_shared<ExportOptions>();
    auto re = std::make_shared<ReposeExport>();
    CLI::App* repose = add_common(cmd->add_subcommand("repose", "the lifted-cylinder test on a packing"), *ro);
    repose->add_option("--config", re->config, "JSON parameter file (see soils/scenarios/)");
    repose->add_option("--combo", re->combo, "combination: paper name (HSD-mindlin-none) or id; default the file's or HSD-linear-linear");
    repose->add_option("--seed", re->seed, "the fill's seed when no --packing is given (default: the file's, else 1)");
    repose->add_option("--packing", re->packing, "a `soildem repose` result (.h5): its settled fill is the packing; "
                       "default: soildem runs the fill here")->check(CLI::ExistingFile);
    repose->add_option("--presettle", re->presettle, "[s] LAMMPS settles the read packing this long before the lift")->capture_default_str();
    repose->callback([ro, re] { export_repose(*ro, *re); });

    auto tj = std::make_shared<bool>(false);
    CLI::App* table = cmd->add_subcommand("table", "print what maps to LAMMPS 29Sep2021 and LIGGGHTS 3.8.0, how, and what is refused");
    table->add_flag("--json", *tj, "as JSON");
    table->callback([tj] {
        if (!*tj) {
            std::cout << peer_law_table_markdown();
            return;
        }
        json rows = json::array();
        for (const LawMapping& r : peer_law_table())
            rows.push_back({{"law", r.law}, {"lammps", {{"maps", r.lammps_fidelity}, {"how", r.lammps}}},
                            {"liggghts", {{"maps", r.liggghts_fidelity}, {"how", r.liggghts}}}});
        print_json(rows);
    });
}

}  // namespace soildem::cli

#endif
