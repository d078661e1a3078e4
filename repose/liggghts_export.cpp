// soildem's laws and cases as LIGGGHTS-PUBLIC 3.8.0 decks (repose/liggghts_export.hpp for the conventions).
#include "liggghts_export.hpp"

#include "contact_laws/laws.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace soildem {

namespace {

std::string num(double x) { return deck_number(x); }
bool is(std::string_view a, std::string_view b) { return a == b; }

/// One interaction: who meets whom, with what.
struct Interaction {
    InteractionSpec spec;
    PairMaterial material;
    PairGeometry geometry;
    bool wall = false;
    std::string who;
    double reference_overlap = 0;
};

/// The per-type-pair values of one interaction.
struct PairValues {
    double restitution = 1, friction = 0, rolling_friction = 0, kn = 0, kt = 0, gamman = 0;
};

void refuse_unmappable(const ModelChoice& m, const Interaction& c) {
    const std::string normal{to_string(m.normal)}, cohesion{to_string(m.cohesion)};
    const InteractionSpec& s = c.spec;
    auto refuse = [&](const std::string& why) { throw ExportRefused(c.who + ": " + why); };
    if (has_added_cohesion(s))
        refuse("added cohesion (bridge_volume, added_work_of_adhesion, added_force_fraction): LIGGGHTS allows one cohesion model");
    if (is(normal, "HLS"))
        refuse("HLS: LIGGGHTS 3.8's hooke/hysteresis takes k1 from characteristicVelocity and its phiF holds for one impact speed "
               "(scripts/bench/peers/MAPPING.md N2): not written");
    if (cohesion_acts(m, s)) refuse(cohesion + " cohesion has no LIGGGHTS-PUBLIC 3.8 equivalent written (no JKR, no constant force, no bonds)");
}

/// `model ... tangential ... [rolling_friction ...]` and its keywords: one model for every pair in LIGGGHTS.
std::string model_words(const ModelChoice& m, const std::vector<Interaction>& all, std::vector<std::string>& differences,
                        std::string& keywords) {
    const std::string normal{to_string(m.normal)}, tangential{to_string(m.tangential)}, rolling{to_string(m.rolling)};
    for (const Interaction& c : all) refuse_unmappable(m, c);
    std::string w = is(normal, "LSD") ? "model hooke/stiffness" : "model hertz";
    w += is(tangential, "linear") || is(tangential, "mindlin") ? " tangential history" : " tangential no_history";
    if (is(rolling, "A")) w += " rolling_friction cdt";
    if (is(rolling, "C")) w += " rolling_friction epsd";
    // The keywords follow the models (in a wall fix: after the wall's arguments). Their order matters to LIGGGHTS
    // 3.8: "limitForce on tangential_damping off" left the force unclipped (a head-on HSD collision returned
    // 0.49998 against 0.49991), "tangential_damping off limitForce on" clips it.
    // soildem's linear law has no tangential dashpot; Mindlin's damps while sticking, LIGGGHTS's while sticking too
    // (coulomb as no_history is the tangential dashpot alone: off, it is no friction at all, e_t = 1 measured)
    std::string k = is(tangential, "mindlin") || is(tangential, "coulomb") ? "tangential_damping on" : "tangential_damping off";
    bool clip = !is(normal, "LSD");
    if (is(normal, "LSD")) {
        clip = all.front().spec.lsd_clip_tension;
        for (const Interaction& c : all)
            if (c.spec.lsd_clip_tension != clip)
                throw ExportRefused(c.who + ".lsd_clip_tension differs between the interactions: LIGGGHTS's limitForce is one for all");
        k += " absolute_damping on";
    }
    k += clip ? " limitForce on" : " limitForce off";
    keywords = k;
    if (is(tangential, "mindlin"))
        differences.push_back("Mindlin-Deresiewicz as LIGGGHTS tangential history: a stored displacement on 8 G* a up to mu N (no "
                              "micro-slip, no Masing branches, no unloading rescale), damped with beta of the typed restitution");
    if (is(tangential, "linear"))
        differences.push_back(is(normal, "LSD") ? "linear friction as LIGGGHTS tangential history: a stored displacement projected "
                                                  "onto the new contact plane without restoring its length"
                                                : "linear friction as LIGGGHTS tangential history: k_t = 8 G* a (soildem "
                                                  "r_K 2 E* a), a stored displacement (no unloading rescale)");
    if (is(tangential, "coulomb"))
        differences.push_back("coulomb as LIGGGHTS no_history: the normal dashpot's gamma_t |v_t| capped at mu_d N, for soildem's "
                              "one-step stop force m_t |v_t| / dt");
    if (is(rolling, "A"))
        differences.push_back("rolling A as cdt: mu_r R* times the elastic normal force (no dashpot part), no bound by the spin "
                              "(it may jitter about rest)");
    if (is(rolling, "C"))
        differences.push_back("rolling C as epsd without its dashpot: epsd adds the dashpot moment uncapped while the spring is below "
                              "the limit (soildem caps spring and dashpot together at mu_r N R_r), which at these grains brakes a "
                              "sphere rolling down a heap with 5-100 times the limit (helper-18: heaps 25.25 mm with it, 14.77 "
                              "without, soildem 16.01 without); and K_r from LIGGGHTS's k_n, on Hertz (4/3) E* a, 2/3 of soildem's 2 E* a");
    return w;
}

PairValues pair_values(const ModelChoice& m, const Interaction& c, std::vector<std::string>& differences) {
    PairValues v;
    const InteractionSpec& s = c.spec;
    const std::string normal{to_string(m.normal)}, tangential{to_string(m.tangential)}, rolling{to_string(m.rolling)};
    const double eps = s.restitution;
    if (is(normal, "LSD")) {
        v.kn = linear_stiffness(c.material, c.geometry, s);
        v.gamman = 2 * LinearSpringDashpot::damping_ratio(eps, s.lsd_clip_tension) * std::sqrt(c.geometry.mass_eff * v.kn);
        v.kt = s.tangential_stiffness_ratio * v.kn;
        v.restitution = eps;  // read by nothing in hooke/stiffness with absolute damping; LIGGGHTS wants it set
    } else {
        const double alpha = HertzSpringDashpot::damping_coefficient(eps, true);
        v.restitution = alpha * alpha < 5 ? std::exp(-M_PI * alpha / std::sqrt(5 - alpha * alpha)) : 0;
        if (!(v.restitution > 0.05))
            throw ExportRefused(c.who + ".restitution = " + format_value(eps) + ": its dashpot alpha = " + format_value(alpha) +
                                " needs a LIGGGHTS coefficientRestitution of " + format_value(v.restitution) + ", LIGGGHTS accepts (0.05, 1]");
    }
    const double mu_s = s.friction_static, mu_d = s.friction_dynamic;
    if (is(tangential, "coulomb")) v.friction = mu_d;
    else if (!is(tangential, "none")) v.friction = mu_s;
    if (!is(tangential, "none") && mu_s != mu_d)
        differences.push_back(c.who + ": one friction coefficient mu = " + format_value(v.friction) + " (soildem's mu_s = " +
                              format_value(mu_s) + ", mu_d = " + format_value(mu_d) + ")");
    if (!is(rolling, "none")) v.rolling_friction = s.rolling_friction;
    return v;
}

/// `fix ID all property/global NAME peratomtypepair n v11 v12 ... vnn` from a symmetric table of values.
std::string pair_property(const std::string& id, const std::string& name, const std::vector<std::vector<double>>& t) {
    std::string line = "fix             " + id + " all property/global " + name + " peratomtypepair " + std::to_string(t.size());
    for (const auto& row : t)
        for (double x : row) line += " " + num(x);
    return line + "\n";
}

/// The materials, the coefficient tables and the pair style for `types` atom types: types[0] the particles,
/// the others walls; pair(1, k) is interaction k - 1 (0 = particle-particle); wall-wall pairs copy the first wall's.
std::string materials_and_model(const ModelChoice& m, const std::vector<Material>& types, const std::vector<Interaction>& pairs,
                                std::vector<std::string>& differences, std::string& model, std::string& keywords) {
    model = model_words(m, pairs, differences, keywords);
    std::vector<PairValues> values;
    for (const Interaction& c : pairs) values.push_back(pair_values(m, c, differences));
    const std::size_t n = types.size();
    auto table = [&](double PairValues::*field) {
        std::vector<std::vector<double>> t(n, std::vector<double>(n));
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t j = 0; j < n; ++j) {
                const std::size_t k = i == 0 ? j : j == 0 ? i : 1;  // a pair with the particles, else the first wall's
                t[i][j] = values[std::min(k, values.size() - 1)].*field;
            }
        return t;
    };
    std::ostringstream out;
    out << "fix             m1 all property/global youngsModulus peratomtype";
    for (const Material& t : types) out << " " << num(std::isinf(t.young) ? 1e15 : t.young);
    out << "\nfix             m2 all property/global poissonsRatio peratomtype";
    for (const Material& t : types) {
        if (t.poisson < 0 || t.poisson > 0.5)
            throw ExportRefused("poisson = " + format_value(t.poisson) + ": LIGGGHTS requires 0 <= poissonsRatio <= 0.5");
        out << " " << num(t.poisson);
    }
    out << "\n" << pair_property("m3", "coefficientRestitution", table(&PairValues::restitution))
        << pair_property("m4", "coefficientFriction", table(&PairValues::friction));
    const std::string rolling{to_string(m.rolling)};
    if (!is(rolling, "none")) out << pair_property("m5", "coefficientRollingFriction", table(&PairValues::rolling_friction));
    const std::vector<std::vector<double>> zeros(n, std::vector<double>(n, 0.0));
    // epsd without its dashpot (model_words says why); soildem's linear law has no tangential dashpot either
    if (is(rolling, "C")) out << pair_property("m6", "coefficientRollingViscousDamping", zeros);
    if (is(to_string(m.normal), "LSD"))
        out << pair_property("m7", "kn", table(&PairValues::kn)) << pair_property("m8", "kt", table(&PairValues::kt))
            << pair_property("m9", "gamman_abs", table(&PairValues::gamman))
            << pair_property("m10", "gammat_abs", zeros);
    return out.str();
}

std::string header(const std::vector<Material>& types) {
    bool soft = false, hard = false;
    for (const Material& t : types) {
        soft = soft || t.young < 5e6;
        hard = hard || t.young > 1e9;
    }
    return std::string("units           si\natom_style      granular\natom_modify     map array\nboundary        f f f\n"
                       "newton          off\ncommunicate     single vel yes\n") +
           (soft ? "soft_particles  yes\n" : "") + (hard ? "hard_particles  yes\n" : "");
}

/// ASCII STL: an open tube of `n` flat faces whose midlines lie at radius r (vertices at r / cos(pi/n)), or a disk.
std::string stl_tube(double r, double height, int n) {
    std::ostringstream s;
    s << "solid tube\n";
    const double rv = r / std::cos(M_PI / n);
    for (int k = 0; k < n; ++k) {
        const double a0 = 2 * M_PI * k / n, a1 = 2 * M_PI * (k + 1) / n, am = 0.5 * (a0 + a1);
        const double x0 = rv * std::cos(a0), y0 = rv * std::sin(a0), x1 = rv * std::cos(a1), y1 = rv * std::sin(a1);
        const std::string nrm = num(-std::cos(am)) + " " + num(-std::sin(am)) + " 0";
        for (int t = 0; t < 2; ++t) {
            s << "facet normal " << nrm << "\n outer loop\n";
            if (t == 0) s << "  vertex " << num(x0) << " " << num(y0) << " 0\n  vertex " << num(x1) << " " << num(y1) << " 0\n  vertex "
                          << num(x1) << " " << num(y1) << " " << num(height) << "\n";
            else s << "  vertex " << num(x0) << " " << num(y0) << " 0\n  vertex " << num(x1) << " " << num(y1) << " " << num(height)
                   << "\n  vertex " << num(x0) << " " << num(y0) << " " << num(height) << "\n";
            s << " endloop\nendfacet\n";
        }
    }
    s << "endsolid tube\n";
    return s.str();
}
std::string stl_disk(double r, int n) {
    std::ostringstream s;
    s << "solid base\n";
    for (int k = 0; k < n; ++k) {
        const double a0 = 2 * M_PI * k / n, a1 = 2 * M_PI * (k + 1) / n;
        s << "facet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex " << num(r * std::cos(a0)) << " " << num(r * std::sin(a0))
          << " 0\n  vertex " << num(r * std::cos(a1)) << " " << num(r * std::sin(a1)) << " 0\n endloop\nendfacet\n";
    }
    s << "endsolid base\n";
    return s.str();
}

}  // namespace

PeerDeck liggghts_collision_deck(const CollisionCase& c) {
    PeerDeck deck;
    if (c.spin != 0)
        throw ExportRefused("spin = " + format_value(c.spin) + " rad/s: LIGGGHTS 3.8's set and velocity commands cannot give a sphere "
                            "a spin (not written)");
    const bool wall = c.radius2 <= 0;
    const double r2 = wall ? c.radius : c.radius2;
    const double m1 = c.particle.density * 4.0 / 3.0 * M_PI * std::pow(c.radius, 3), m2 = c.particle.density * 4.0 / 3.0 * M_PI * std::pow(r2, 3);
    std::vector<Interaction> pairs = {{c.spec, mix(c.particle, c.particle), sphere_sphere(c.radius, m1, r2, m2), false, "particle_particle"}};
    if (wall) pairs.push_back({c.spec, mix(c.particle, c.wall), sphere_wall(c.radius, m1), true, "particle_wall"});
    if (wall) pairs.erase(pairs.begin());  // the wall case has no particle pair; type pair (1,1) copies the wall's
    const std::vector<Material> types = {c.particle, wall ? c.wall : c.particle};
    std::string model, keywords;
    const std::string materials = materials_and_model(c.model, types, pairs, deck.differences, model, keywords);

    const double gap = 1e-4 * c.radius + c.spec.adhesive_distance;
    const double x2 = c.radius + r2 + gap, span = 20 * (c.radius + r2);
    std::ostringstream in;
    in << "# soildem export: two-body collision, " << to_string(c.model) << (wall ? " against a wall" : " sphere on sphere")
       << " (LIGGGHTS-PUBLIC 3.8.0)\n# body 1 at the origin moving +x (normal) and +y (tangential), spin about z; body 2 (or the wall) "
          "ahead along +x\n# every step to series.txt: step fx1 fy1 vx1 vy1 vx2 vy2 wz1\n"
       << header(types) << "region          box block " << num(-span) << " " << num(span) << " " << num(-span) << " " << num(span) << " "
       << num(-span) << " " << num(span) << " units box\ncreate_box      2 box\ncreate_atoms    1 single 0 0 0 units box\n";
    if (!wall) in << "create_atoms    1 single " << num(x2) << " 0 0 units box\n";
    in << "set             atom 1 diameter " << num(2 * c.radius) << " density " << num(c.particle.density) << "\n";
    if (!wall) in << "set             atom 2 diameter " << num(2 * r2) << " density " << num(c.particle.density) << "\n";
    in << "velocity        all set 0 0 0 units box\n"
       << "group           one id 1\nvelocity        one set " << num(c.v_normal) << " " << num(c.v_tangential) << " 0 units box\n"
       << "neighbor        " << num(0.2 * c.radius) << " bin\nneigh_modify    delay 0\n"
       << materials << "pair_style      gran " << model << " " << keywords << "\npair_coeff      * *\nfix             integrate all nve/sphere\n";
    if (wall) in << "fix             wall all wall/gran " << model << " primitive type 2 xplane " << num(x2 - r2) << " " << keywords << "\n";
    in << "timestep        " << num(c.dt) << "\ncompute         spin all property/atom omegaz\n"
       << "variable        st equal step\nvariable        fx1 equal fx[1]\nvariable        fy1 equal fy[1]\n"
       << "variable        vx1 equal vx[1]\nvariable        vy1 equal vy[1]\n"
       << (wall ? "variable        vx2 equal 0\nvariable        vy2 equal 0\n" : "variable        vx2 equal vx[2]\nvariable        vy2 equal vy[2]\n")
       << "variable        wz1 equal c_spin[1]\n"
       << "fix             out all print 1 \"${st} ${fx1} ${fy1} ${vx1} ${vy1} ${vx2} ${vy2} ${wz1}\" file series.txt screen no\n"
       << "thermo          " << std::max<long>(1, c.steps) << "\nrun             " << c.steps << "\n";
    deck.input = in.str();
    deck.meta = {{"case", "collision"}, {"engine", "liggghts"}, {"model", to_string(c.model)}, {"wall", wall}, {"v_normal_m_s", c.v_normal}, {"v_tangential_m_s", c.v_tangential}, {"dt_s", c.dt},
                 {"steps", c.steps}, {"pair_style", "gran " + model + " " + keywords}, {"exact", deck.differences.empty()}, {"differences", deck.differences}};
    return deck;
}

PeerDeck liggghts_repose_deck(const ReposeConfig& cfg, const std::vector<Vec3>& position, const std::vector<double>& radius, double dt,
                              double presettle_time) {
    PeerDeck deck;
    if (position.empty() || position.size() != radius.size()) throw ExportRefused("the packing has no particles");
    const double r_min = *std::min_element(radius.begin(), radius.end()), r_max = *std::max_element(radius.begin(), radius.end());
    if (to_string(cfg.model.normal) == "LSD" && r_max > r_min * (1 + 1e-12))
        throw ExportRefused("the packing's radii span " + format_value(r_min) + "-" + format_value(r_max) + " m: LSD's K is kept per "
                            "atom type pair; export writes one particle type (geometry.size_spread = 0)");
    const double r = 0.5 * (r_min + r_max), rho = cfg.particle.density, m = rho * 4.0 / 3.0 * M_PI * r * r * r;
    std::vector<Interaction> pairs = {
        {cfg.particle_particle, mix(cfg.particle, cfg.particle), sphere_sphere(r, m, r, m), false, "particle_particle"},
        {cfg.particle_cylinder, mix(cfg.particle, cfg.cylinder_wall), sphere_wall(r, m), true, "particle_cylinder"},
        {cfg.particle_base, mix(cfg.particle, cfg.base_wall), sphere_wall(r, m), true, "particle_base"}};
    const std::vector<Material> types = {cfg.particle, cfg.cylinder_wall, cfg.base_wall};
    std::string model, keywords;
    const std::string materials = materials_and_model(cfg.model, types, pairs, deck.differences, model, keywords);
    deck.differences.push_back("protocol: the final settle runs settle_max_time = " + format_value(cfg.protocol.settle_max_time) +
                               " s (soildem stops once H and the profile are steady); the packing settles " + format_value(presettle_time) +
                               " s first (it arrives without contact history); the cylinder is a tube of 256 flat faces, and "
                               "taking it away restarts the base contacts' histories (LIGGGHTS takes one mesh wall fix)");

    const Geometry& geo = cfg.geometry;
    const Protocol& p = cfg.protocol;
    const double floor = -3 * 2 * r_max, base_r = 0.5 * geo.base_diameter, cyl_r = 0.5 * geo.cylinder_diameter;
    double top = 0;
    for (std::size_t i = 0; i < position.size(); ++i) top = std::max(top, position[i].z() + radius[i]);
    const double half = base_r + 0.05, box_top = std::max(top, geo.cylinder_height) + p.lift_max_height + 0.02;
    std::ostringstream data;
    data << "soildem packing: " << position.size() << " spheres (" << to_string(cfg.model) << ")\n\n" << position.size()
         << " atoms\n3 atom types\n\n" << num(-half) << " " << num(half) << " xlo xhi\n" << num(-half) << " " << num(half) << " ylo yhi\n"
         << num(floor) << " " << num(box_top) << " zlo zhi\n\nAtoms\n\n";
    for (std::size_t i = 0; i < position.size(); ++i)
        data << i + 1 << " 1 " << num(2 * radius[i]) << " " << num(rho) << " " << num(position[i].x()) << " " << num(position[i].y()) << " "
             << num(position[i].z()) << "\n";
    deck.data = data.str();
    deck.files = {{"tube.stl", stl_tube(cyl_r, geo.cylinder_height, 256)}, {"base.stl", stl_disk(base_r, 256)}};

    const long presettle = std::lround(presettle_time / dt), check = std::max(1L, std::lround(1e-3 / dt));
    const long settle = std::lround(p.settle_max_time / dt), max_pieces = std::lround(p.lift_max_height / p.lift_speed / 1e-3) + 1;
    const std::string wall_fix = "fix             walls all wall/gran " + model;
    std::ostringstream in;
    in << "# soildem export: the lifted-cylinder test, " << to_string(cfg.model) << ", on packing.data (LIGGGHTS-PUBLIC 3.8.0)\n"
       << "# the cylinder (tube.stl, inner radius " << cyl_r << " m) on the base (base.stl, radius " << base_r << " m); lift at " << p.lift_speed
       << " m/s until its bottom is " << p.lift_clearance << " m above the highest top (or at " << p.lift_max_height
       << " m), tested every " << check << " steps; final settle " << settle << " steps; final.dump: id x y z radius\n"
       << header(types) << "read_data       packing.data\nneighbor        " << num(cfg.numerics.skin) << " bin\nneigh_modify    delay 0\n"
       << materials << "pair_style      gran " << model << " " << keywords << "\npair_coeff      * *\n"
       << "fix             tube_mesh all mesh/surface file tube.stl type 2\nfix             base_mesh all mesh/surface file base.stl type 3\n"
       << wall_fix << " mesh n_meshes 2 meshes tube_mesh base_mesh " << keywords << "\n"
       << "fix             integrate all nve/sphere\nfix             gravity all gravity " << num(kGravity) << " vector 0.0 0.0 -1.0\n"
       << "timestep        " << num(dt) << "\ncompute         rad all property/atom radius\nvariable        top atom z+c_rad\n"
       << "compute         maxtop all reduce max v_top\ncompute         ke all ke\nthermo_style    custom step atoms c_ke c_maxtop\n"
       << "thermo_modify   lost ignore norm no\nthermo          " << 50 * check << "\n"
       << "run             " << presettle << "\n"
       << "variable        lift_start equal " << presettle << "\n"
       << "variable        bottom equal " << num(p.lift_speed) << "*(step-v_lift_start)*dt\n"
       << "variable        done equal (v_bottom>=c_maxtop+" << num(p.lift_clearance) << ")||(v_bottom>=" << num(p.lift_max_height) << ")\n"
       << "fix             lift all move/mesh mesh tube_mesh linear 0. 0. " << num(p.lift_speed) << "\n"
       << "variable        piece loop " << max_pieces << "\nlabel           lift_piece\n"
       << "run             " << check << " post no\n"
       << "if              \"${done} > 0.5\" then \"jump SELF lift_end\"\n"
       << "next            piece\njump            SELF lift_piece\nlabel           lift_end\n"
       << "unfix           lift\nvariable        final_bottom equal ${bottom}\nvariable        lift_steps equal step-v_lift_start\n"
       << "print           \"lift_steps ${lift_steps}\"\n"
       << "variable        in atom z>=${final_bottom}\ncompute         inside all reduce sum v_in\nvariable        carried equal c_inside\n"
       << "thermo_style    custom step atoms c_ke c_inside\nrun             0\nprint           \"carried ${carried}\"\n"
       << "if              \"${carried} == 0\" then \"unfix walls\" \"unfix tube_mesh\" \"" << wall_fix << " mesh n_meshes 1 meshes base_mesh " << keywords << "\"\n"
       << "thermo_style    custom step atoms c_ke\nrun             " << settle << "\n"
       << "write_dump      all custom final.dump id x y z radius\n";
    deck.input = in.str();
    deck.meta = {{"case", "repose"}, {"engine", "liggghts"}, {"model", to_string(cfg.model)}, {"seed", cfg.seed},
                 {"particles", position.size()}, {"dt_s", dt}, {"presettle_steps", presettle}, {"settle_steps", settle},
                 {"base_diameter_m", geo.base_diameter}, {"pair_style", "gran " + model + " " + keywords}, {"exact", false},
                 {"differences", deck.differences}};
    return deck;
}

}  // namespace soildem
