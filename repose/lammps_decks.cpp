// LAMMPS input decks for a two-body collision and for the lifted-cylinder test (repose/lammps_export.hpp).
#include "lammps_export.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace soildem {

namespace {

std::string num(double x) { return deck_number(x); }

void add_differences(std::vector<std::string>& all, const std::string& who, const GranularCoefficients& c) {
    for (const std::string& d : c.differences) all.push_back(who + ": " + d);
}

const char* kHeader =
    "units           si\n"
    "atom_style      sphere\n"
    "atom_modify     map array\n"
    "boundary        f f f\n"
    "newton          off\n"
    "comm_modify     vel yes\n";

nlohmann::json coefficients_json(const std::string& words, double e_in) {
    return {{"words", words}, {"tsuji_restitution_input", e_in}};
}


}  // namespace

PeerDeck lammps_collision_deck(const CollisionCase& c) {
    PeerDeck deck;
    const bool wall = c.radius2 <= 0;
    const double r2 = wall ? c.radius : c.radius2;
    const double m1 = c.particle.density * 4.0 / 3.0 * M_PI * std::pow(c.radius, 3);
    const double m2 = c.particle.density * 4.0 / 3.0 * M_PI * std::pow(r2, 3);
    GranularCase g{c.model, c.spec, wall ? mix(c.particle, c.wall) : mix(c.particle, c.particle),
                   wall ? sphere_wall(c.radius, m1) : sphere_sphere(c.radius, m1, r2, m2), wall, 0, c.dt,
                   wall ? "particle_wall" : "particle_particle"};
    g.reference_overlap = static_overlap(g, reference_load(c.radius, c.particle.density, 60e-3));
    const GranularCoefficients k = lammps_coefficients(g);
    add_differences(deck.differences, g.who, k);

    // collision_setup's start (verification/two_body.cpp): a gap of 1e-4 R1 plus the cohesion's reach
    const double gap = 1e-4 * c.radius + c.spec.adhesive_distance;
    const double x2 = c.radius + r2 + gap, span = 20 * (c.radius + r2);
    std::ostringstream in;
    in << "# soildem export: two-body collision, " << to_string(c.model) << (wall ? " against a wall" : " sphere on sphere")
       << "\n# body 1 at the origin moving +x (normal) and +y (tangential), spin about z; body 2 (or the wall) ahead along +x\n"
       << "# every step to series.txt: step fx1 fy1 vx1 vy1 vx2 vy2 wz1\n"
       << kHeader
       << "region          box block " << num(-span) << " " << num(span) << " " << num(-span) << " " << num(span) << " "
       << num(-span) << " " << num(span) << " units box\n"
       << "create_box      1 box\n"
       << "create_atoms    1 single 0 0 0 units box\n";
    if (!wall) in << "create_atoms    1 single " << num(x2) << " 0 0 units box\n";
    in << "set             atom 1 diameter " << num(2 * c.radius) << " density " << num(c.particle.density) << "\n";
    if (!wall) in << "set             atom 2 diameter " << num(2 * r2) << " density " << num(c.particle.density) << "\n";
    in << "velocity        all set 0 0 0 units box\n"
       << "set             atom 1 vx " << num(c.v_normal) << " vy " << num(c.v_tangential) << " omega 0 0 " << num(c.spin) << "\n"
       << "neighbor        " << num(0.2 * c.radius) << " bin\n"
       << "neigh_modify    delay 0 every 1 check yes\n"
       << "pair_style      granular\n"
       << "pair_coeff      * * " << k.words << "\n"
       << "fix             integrate all nve/sphere\n";
    if (wall) in << "fix             wall all wall/gran granular " << k.words << " xplane NULL " << num(x2 - r2) << "\n";
    in << "timestep        " << num(c.dt) << "\n"
       << "compute         spin all property/atom omegaz\n";
    const std::string second = wall ? "0 0" : "$(vx[2]:%.17g) $(vy[2]:%.17g)";
    in << "fix             out all print 1 \"$(step) $(fx[1]:%.17g) $(fy[1]:%.17g) $(vx[1]:%.17g) $(vy[1]:%.17g) " << second
       << " $(c_spin[1]:%.17g)\" file series.txt screen no\n"
       << "thermo          " << std::max<long>(1, c.steps) << "\n"
       << "run             " << c.steps << "\n";
    deck.input = in.str();
    deck.meta = {{"case", "collision"}, {"engine", "lammps"}, {"model", to_string(c.model)}, {"wall", wall}, {"v_normal_m_s", c.v_normal}, {"v_tangential_m_s", c.v_tangential},
                 {"dt_s", c.dt}, {"steps", c.steps}, {"reference_overlap_m", g.reference_overlap},
                 {"coefficients", coefficients_json(k.words, k.restitution_input)}, {"exact", deck.differences.empty()},
                 {"differences", deck.differences}};
    return deck;
}

PeerDeck lammps_repose_deck(const ReposeConfig& cfg, const std::vector<Vec3>& position, const std::vector<double>& radius,
                              double dt, double presettle_time) {
    PeerDeck deck;
    if (position.empty() || position.size() != radius.size()) throw ExportRefused("the packing has no particles");
    const double r_min = *std::min_element(radius.begin(), radius.end()), r_max = *std::max_element(radius.begin(), radius.end());
    const bool size_dependent = to_string(cfg.model.normal) == "LSD" || to_string(cfg.model.rolling) == "C" ||
                                to_string(cfg.model.cohesion) == "constant";
    if (size_dependent && r_max > r_min * (1 + 1e-12))
        throw ExportRefused("the packing's radii span " + format_value(r_min) + "-" + format_value(r_max) + " m: " +
                            to_string(cfg.model) + " has per-pair coefficients (K, k_roll or dmt's gamma) that LAMMPS keeps per "
                            "atom type; export writes one type (geometry.size_spread = 0)");
    const double r = 0.5 * (r_min + r_max), rho = cfg.particle.density;
    const double m = rho * 4.0 / 3.0 * M_PI * r * r * r;
    const double load = reference_load(r, rho, cfg.protocol.fill_height);
    auto coefficients = [&](const InteractionSpec& spec, const Material& other, bool wall, const char* who) {
        GranularCase g{cfg.model, spec, mix(cfg.particle, other), wall ? sphere_wall(r, m) : sphere_sphere(r, m, r, m), wall, 0, dt, who};
        g.reference_overlap = static_overlap(g, load);
        GranularCoefficients k = lammps_coefficients(g);
        add_differences(deck.differences, who, k);
        return std::make_pair(k, g.reference_overlap);
    };
    const auto [pp, s_ref] = coefficients(cfg.particle_particle, cfg.particle, false, "particle_particle");
    const auto pc = coefficients(cfg.particle_cylinder, cfg.cylinder_wall, true, "particle_cylinder").first;
    const auto pb = coefficients(cfg.particle_base, cfg.base_wall, true, "particle_base").first;
    deck.differences.push_back("protocol: the final settle runs settle_max_time = " + format_value(cfg.protocol.settle_max_time) +
                               " s (soildem stops once H and the profile are steady); the packing settles " +
                               format_value(presettle_time) + " s first (it arrives without contact history); the cylinder "
                               "acts by its inner face only (soildem's thin shell also by its rims)");

    const Geometry& geo = cfg.geometry;
    const double floor = -3 * 2 * r_max, base_r = 0.5 * geo.base_diameter, cyl_r = 0.5 * geo.cylinder_diameter;
    double top = 0;
    for (std::size_t i = 0; i < position.size(); ++i) top = std::max(top, position[i].z() + radius[i]);
    const double half = base_r + 0.05, box_top = std::max(top, geo.cylinder_height) + cfg.protocol.lift_max_height + 0.02;
    std::ostringstream data;
    data << "soildem packing: " << position.size() << " spheres (" << to_string(cfg.model) << ")\n\n"
         << position.size() << " atoms\n1 atom types\n\n"
         << num(-half) << " " << num(half) << " xlo xhi\n" << num(-half) << " " << num(half) << " ylo yhi\n"
         << num(floor) << " " << num(box_top) << " zlo zhi\n\nAtoms # sphere\n\n";
    for (std::size_t i = 0; i < position.size(); ++i)
        data << i + 1 << " 1 " << num(2 * radius[i]) << " " << num(rho) << " " << num(position[i].x()) << " " << num(position[i].y())
             << " " << num(position[i].z()) << "\n";
    deck.data = data.str();

    const long presettle = std::lround(presettle_time / dt), check = std::max(1L, std::lround(1e-3 / dt));
    const long settle = std::lround(cfg.protocol.settle_max_time / dt);
    const Protocol& p = cfg.protocol;
    std::ostringstream in;
    in << "# soildem export: the lifted-cylinder test, " << to_string(cfg.model) << ", on packing.data\n"
       << "# the cylinder (inner radius " << cyl_r << " m, " << geo.cylinder_height << " m tall) on a base of radius " << base_r
       << " m; lift at " << p.lift_speed << " m/s until its bottom is " << p.lift_clearance << " m above the highest top (or at "
       << p.lift_max_height << " m), tested every " << check << " steps; final settle " << settle << " steps; final.dump: id x y z radius\n"
       << kHeader
       << "read_data       packing.data\n"
       << "neighbor        " << num(cfg.numerics.skin) << " bin\n"
       << "neigh_modify    delay 0 every 1 check yes\n"
       << "pair_style      granular\n"
       << "pair_coeff      * * " << pp.words << "\n"
       << "fix             integrate all nve/sphere\n"
       << "fix             gravity all gravity " << num(kGravity) << " vector 0 0 -1\n"
       << "timestep        " << num(dt) << "\n"
       << "region          base cylinder z 0 0 " << num(base_r) << " " << num(-5e-3) << " 0.0 side out units box\n"
       << "fix             base all wall/gran/region granular " << pb.words << " region base\n"
       << "variable        lift_start equal " << presettle << "\n"
       << "variable        bottom equal " << num(p.lift_speed) << "*(step-v_lift_start)*dt*(step>v_lift_start)\n"
       << "region          tube cylinder z 0 0 " << num(cyl_r) << " 0.0 " << num(geo.cylinder_height)
       << " side in open 1 open 2 move NULL NULL v_bottom units box\n"
       << "fix             tube all wall/gran/region granular " << pc.words << " region tube\n"
       << "compute         rad all property/atom radius\n"
       << "variable        top atom z+c_rad\n"
       << "compute         maxtop all reduce max v_top\n"
       << "variable        in atom z>=v_bottom\n"
       << "compute         inside all reduce sum v_in\n"
       << "variable        done equal (v_bottom>=c_maxtop+" << num(p.lift_clearance) << ")||(v_bottom>=" << num(p.lift_max_height) << ")\n"
       << "compute         ke all ke\n"
       << "thermo_style    custom step atoms c_ke c_maxtop v_bottom c_inside\n"
       << "thermo_modify   lost ignore norm no\n"
       << "thermo          " << 50 * check << "\n"
       << "run             " << presettle << "\n"
       << "fix             stop all halt " << check << " v_done > 0.5 error continue\n"
       << "run             " << std::lround((p.lift_max_height / p.lift_speed) / dt) + check << "\n"
       << "unfix           stop\n"
       << "variable        lift_steps equal step-v_lift_start\n"
       << "print           \"lift_steps ${lift_steps}\"\n"
       << "variable        final_bottom equal ${bottom}\n"
       << "variable        bottom delete\n"
       << "variable        bottom equal ${final_bottom}\n"
       << "variable        carried equal c_inside\n"
       << "run             0 post no\n"
       << "print           \"carried ${carried}\"\n"
       << "if              \"${carried} == 0\" then \"unfix tube\"\n"
       << "run             " << settle << "\n"
       << "write_dump      all custom final.dump id x y z c_rad modify sort id\n";
    deck.input = in.str();
    deck.meta = {{"case", "repose"}, {"engine", "lammps"}, {"model", to_string(cfg.model)}, {"seed", cfg.seed},
                 {"particles", position.size()}, {"dt_s", dt}, {"presettle_steps", presettle}, {"settle_steps", settle},
                 {"reference_overlap_m", s_ref}, {"base_diameter_m", geo.base_diameter},
                 {"coefficients", {{"particle_particle", coefficients_json(pp.words, pp.restitution_input)},
                                   {"particle_cylinder", coefficients_json(pc.words, pc.restitution_input)},
                                   {"particle_base", coefficients_json(pb.words, pb.restitution_input)}}},
                 {"exact", false}, {"differences", deck.differences}};
    return deck;
}

}  // namespace soildem
