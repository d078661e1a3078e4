// Repose engine and protocol on a reduced case. Each test: a scenario, the physical or closed-form
// expectation it is held to, and a tolerance.
#define BOOST_TEST_MODULE repose
#include <boost/test/unit_test.hpp>

#include "repose/config.hpp"
#include "repose/measure.hpp"
#include "repose/output.hpp"
#include "repose/repose.hpp"
#include "reduced_case.hpp"

#include <cmath>
#include <filesystem>

using namespace soildem;

namespace {

/// Half the paper's geometry: cylinder 25 x 30 mm on a 65 mm base, 5 mm spheres (about 120).
ReposeConfig reduced(const std::string& combo, unsigned long seed = 1) {
    ReposeConfig c = test::reduced_case();
    c.model = parse_combination(combo);
    c.seed = seed;
    c.protocol.settle_max_time = 0.6;
    return c;
}

void set_friction(ReposeConfig& c, double mu) {
    for (InteractionSpec* s : {&c.particle_particle, &c.particle_cylinder, &c.particle_base}) {
        s->friction_static = mu;
        s->friction_dynamic = mu;
    }
}

void set_rolling(ReposeConfig& c, RollingId kind, double mu_r) {
    c.model.rolling = kind;
    for (InteractionSpec* s : {&c.particle_particle, &c.particle_cylinder, &c.particle_base}) s->rolling_friction = mu_r;
}

}  // namespace

BOOST_AUTO_TEST_CASE(heap_measurement_of_a_known_cone) {
    // Particles on the surface of a cone of 30 deg and height 30 mm (radius 52 mm, inside the 65 mm base):
    // the height method must give atan(2H/D) exactly and the flank fit the cone's slope within 1 deg.
    const double d = 5e-3, H = 30e-3, slope = std::tan(30 * M_PI / 180);
    std::vector<Vec3> x;
    std::vector<double> r;
    for (double rad = 0; rad < H / slope; rad += 0.5 * d)
        for (int k = 0; k < 24; ++k) {
            const double phi = 2 * M_PI * k / 24;
            const double top = H - slope * rad;
            x.emplace_back(rad * std::cos(phi), rad * std::sin(phi), top - 0.5 * d);
            r.push_back(0.5 * d);
        }
    const HeapMeasurement m = measure_heap(x, r, {0.13, d, 60e-3}, 0);
    BOOST_TEST(m.height == H, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(m.angle_height_deg == std::atan(2 * H / 0.13) * 180 / M_PI, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(std::abs(m.angle_fit_deg - 30.0) < 1.0);
    BOOST_TEST(m.angle_fit_stderr_deg < 1.0);
    BOOST_TEST(!m.reached_base_edge);
    BOOST_TEST(m.collapsed);  // 30 mm < 90 % of the 60 mm fill
}

BOOST_AUTO_TEST_CASE(walls_hold_and_mass_balances) {
    // The cylinder and base are impenetrable within a small overlap; every inserted particle is on the base,
    // spilled over its edge or still carried by the cylinder.
    const ReposeConfig c = reduced("HSD-linear-linear");
    const ReposeResult r = run_repose(c);
    BOOST_TEST_MESSAGE("inserted " << r.particles_inserted << ", on base " << r.particles_on_base << ", spilled "
                                   << r.particles_spilled << ", carried " << r.particles_carried);
    // solid fraction of the filled cylinder: above a loose cubic stack in a narrow tube (0.30 here, only 5
    // diameters wide) and below random close packing (0.64)
    const double d = c.geometry.particle_diameter;
    const double fraction = r.particles_inserted * M_PI * d * d * d / 6 /
                            (M_PI * 0.25 * c.geometry.cylinder_diameter * c.geometry.cylinder_diameter * c.protocol.fill_height);
    BOOST_TEST_MESSAGE("solid fraction of the fill " << fraction);
    BOOST_TEST(fraction > 0.30);
    BOOST_TEST(fraction < 0.64);
    BOOST_TEST(r.particles_inserted == r.particles_on_base + r.particles_spilled + r.particles_carried);
    for (std::size_t i = 0; i < r.position.size(); ++i) {
        const double base_overlap = r.radius[i] - r.position[i].z();
        BOOST_TEST(base_overlap < 0.05 * r.radius[i]);  // settled static load overlaps ~1 % of R here
        BOOST_TEST(std::hypot(r.position[i].x(), r.position[i].y()) < 0.5 * c.geometry.base_diameter + r.radius[i]);
    }
    BOOST_TEST(r.final_settled);
}

BOOST_AUTO_TEST_CASE(frictionless_heap_spreads_flat_frictional_one_stands) {
    // Frictionless, cohesionless spheres cannot hold a slope: the heap ends as a monolayer (H <= d).
    // With friction and rolling resistance the heap keeps more than two layers and a steeper angle.
    ReposeConfig flat = reduced("HSD-linear-constant");
    set_friction(flat, 0.0);
    flat.particle_particle.force_fraction = 0;
    const ReposeResult a = run_repose(flat);
    ReposeConfig rough = reduced("HSD-linear-constant");
    set_friction(rough, 0.75);
    set_rolling(rough, law_id<ElasticPlasticRolling>, 0.3);
    rough.particle_particle.force_fraction = 0;
    const ReposeResult b = run_repose(rough);
    BOOST_TEST_MESSAGE("frictionless H = " << a.heap.height * 1e3 << " mm (" << a.heap.angle_height_deg
                                           << " deg); frictional + rolling C H = " << b.heap.height * 1e3 << " mm ("
                                           << b.heap.angle_height_deg << " deg)");
    BOOST_TEST(a.heap.height < 1.5 * flat.geometry.particle_diameter);
    BOOST_TEST(b.heap.height > 2.0 * rough.geometry.particle_diameter);
    BOOST_TEST(b.heap.angle_height_deg > 2 * a.heap.angle_height_deg + 5);
}

BOOST_AUTO_TEST_CASE(more_friction_never_lowers_the_angle) {
    // Over the same seeds, the mean angle must not fall as friction rises (within 1 deg of noise; one
    // particle layer moves this reduced heap's angle by ~4 deg).
    const double mus[] = {0.05, 0.3, 0.9};
    double previous = -1;
    for (double mu : mus) {
        double sum = 0;
        for (unsigned long seed : {1ul, 2ul}) {
            ReposeConfig c = reduced("HSD-linear-constant", seed);
            set_friction(c, mu);
            set_rolling(c, law_id<ElasticPlasticRolling>, 0.1);
            c.particle_particle.force_fraction = 0;
            sum += run_repose(c).heap.angle_height_deg;
        }
        const double mean = sum / 2;
        BOOST_TEST_MESSAGE("mu = " << mu << ": mean angle " << mean << " deg");
        BOOST_TEST(mean >= previous - 1.0);
        previous = mean;
    }
}

BOOST_AUTO_TEST_CASE(same_seed_same_numbers_any_thread_count) {
    ReposeConfig c = reduced("HSD-mindlin-JKR", 7);
    c.particle_particle.work_of_adhesion = 1.0;
    const ReposeResult a = run_repose(c);
    const ReposeResult b = run_repose(c);
    c.numerics.threads = 2;
    const ReposeResult t = run_repose(c);
    BOOST_TEST(a.steps == b.steps);
    BOOST_TEST(a.steps == t.steps);
    BOOST_TEST(a.position.size() == t.position.size());
    for (std::size_t i = 0; i < a.position.size() && i < t.position.size(); ++i) {
        BOOST_TEST((a.position[i] == b.position[i]));  // bit-identical, not close
        BOOST_TEST((a.position[i] == t.position[i]));
    }
    BOOST_TEST(a.heap.angle_height_deg == t.heap.angle_height_deg);
    ReposeConfig other = reduced("HSD-mindlin-JKR", 8);
    other.particle_particle.work_of_adhesion = 1.0;
    BOOST_TEST(run_repose(other).position != a.position);  // the seed matters
}

BOOST_AUTO_TEST_CASE(bad_configuration_is_refused_naming_the_field) {
    auto refused = [](const nlohmann::json& j, const std::string& field) {
        try {
            config_from_json(j);
        } catch (const std::invalid_argument& e) {
            const std::string what = e.what();
            BOOST_TEST_MESSAGE("refused: " << what);
            return what.find(field) != std::string::npos;
        }
        return false;
    };
    BOOST_TEST(refused({{"particle", {{"young", -1.0}}}}, "particle.young"));
    BOOST_TEST(refused({{"particle", {{"poisson", 0.7}}}}, "particle.poisson"));
    BOOST_TEST(refused({{"particle_particle", {{"restitution", 1.5}}}}, "particle_particle.restitution"));
    BOOST_TEST(refused({{"protocol", {{"fill_height", 0.2}}}}, "protocol.fill_height"));
    BOOST_TEST(refused({{"geometry", {{"base_diameter", 0.01}}}}, "geometry.base_diameter"));
    BOOST_TEST(refused({{"protocol", {{"lift_sped", 0.1}}}}, "protocol.lift_sped"));
    // the refusals quote the one rule text, derived from the laws' traits
    BOOST_TEST(refused({{"combo", "LSD-mindlin-linear"}}, normal_rule_text(MindlinDeresiewicz::info)));
    BOOST_TEST(refused({{"combo", "LSD-coulomb-JKR"}}, normal_rule_text(JohnsonKendallRoberts::info)));
    // added cohesion: ranges, the liquid below a particle's volume, the added JKR's rule
    BOOST_TEST(refused({{"particle_particle", {{"bridge_contact_angle", 2.0}}}}, "particle_particle.bridge_contact_angle"));
    BOOST_TEST(refused({{"particle_particle", {{"bridge_surface_tension", 0.072}, {"bridge_volume", 1e-6}}}},
                       "particle_particle.bridge_volume"));
    BOOST_TEST(refused({{"combo", "LSD-coulomb-linear"}, {"particle_base", {{"added_work_of_adhesion", 0.1}}}},
                       normal_rule_text(AddedCohesion::jkr_info)));
    BOOST_TEST(refused({{"combo", "HSD-coulomb-JKR"}, {"particle_particle", {{"added_work_of_adhesion", 0.1}}}},
                       "particle_particle.added_work_of_adhesion"));
    // a time step above the stable bound is refused before anything runs
    ReposeConfig c = reduced("HSD-coulomb-linear");
    c.numerics.dt = 1e-3;
    BOOST_CHECK_THROW(run_repose(c), InvalidParameter);
}

BOOST_AUTO_TEST_CASE(added_cohesion_fields_in_the_stored_parameters) {
    // Off (0), the added-cohesion fields are left out of the stored parameters, so the runs stored before they
    // existed still match (sweep --resume); set, they are written and read back.
    const nlohmann::json plain = to_json(ReposeConfig());
    BOOST_TEST(!plain["particle_particle"].contains("bridge_volume"));
    BOOST_TEST(!plain["particle_particle"].contains("added_work_of_adhesion"));
    const ReposeConfig wet = config_from_json(
        {{"particle_particle", {{"bridge_surface_tension", 0.072}, {"bridge_contact_angle", 0.2}, {"bridge_volume", 1e-9}}}});
    const nlohmann::json j = to_json(wet);
    BOOST_TEST(j["particle_particle"]["bridge_surface_tension"].get<double>() == 0.072);
    BOOST_TEST(j["particle_particle"]["bridge_contact_angle"].get<double>() == 0.2);
    BOOST_TEST(j["particle_particle"]["bridge_volume"].get<double>() == 1e-9);
    BOOST_TEST(!j["particle_cylinder"].contains("bridge_volume"));
    BOOST_TEST(to_json(config_from_json(j)) == j);
}

BOOST_AUTO_TEST_CASE(results_file_holds_parameters_and_figures) {
    const ReposeConfig c = reduced("LSD-coulomb-linear");
    const ReposeResult r = run_repose(c);
    const std::string path = (std::filesystem::temp_directory_path() / "soildem_test_repose.h5").string();
    write_repose_hdf5(path, c, r);
    BOOST_TEST(std::filesystem::exists(path));
    BOOST_TEST(!std::filesystem::exists(path + ".tmp"));
    std::filesystem::path x(path);
    BOOST_TEST(std::filesystem::exists(x.replace_extension(".xdmf")));
    BOOST_TEST(std::filesystem::file_size(path) > 8 * r.position.size() * 3);
}

BOOST_AUTO_TEST_CASE(contact_histories_survive_neighbour_list_rebuilds) {
    // The Verlet skin only decides how often the list is rebuilt; the contacts, their order in the force sum
    // and their histories must not depend on it. A lost or misplaced tangential spring at a rebuild would
    // change the trajectory, so runs with a thin and a thick skin must agree bit for bit.
    ReposeConfig thin = reduced("HSD-mindlin-linear", 3);
    thin.model.rolling = law_id<ElasticPlasticRolling>;
    thin.particle_particle.rolling_friction = 0.2;
    thin.numerics.skin = 0.1e-3;
    ReposeConfig thick = thin;
    thick.numerics.skin = 1.5e-3;
    const ReposeResult a = run_repose(thin), b = run_repose(thick);
    BOOST_TEST_MESSAGE("rebuilds: thin skin " << a.neighbour_rebuilds << ", thick skin " << b.neighbour_rebuilds);
    BOOST_TEST(a.neighbour_rebuilds > 2 * b.neighbour_rebuilds);  // the two runs really rebuild differently
    BOOST_TEST(a.position.size() == b.position.size());
    bool same = a.position.size() == b.position.size();
    for (std::size_t i = 0; same && i < a.position.size(); ++i) same = a.position[i] == b.position[i];
    BOOST_TEST(same);
}
