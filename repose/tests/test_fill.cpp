// The poured fill and the heap state on real runs. Each test: a scenario, the physical expectation it is held
// to (with its source), and a tolerance.
#define BOOST_TEST_MODULE fill
#include <boost/test/unit_test.hpp>

#include "repose/config.hpp"
#include "repose/engine.hpp"
#include "repose/repose.hpp"
#include "reduced_case.hpp"

#include <cmath>

using namespace soildem;

namespace {

/// The paper's geometry, scenario B's contacts (rolling resistance C, mu_r = 0.2).
ReposeConfig paper_case(const std::string& combo) {
    ReposeConfig c;
    c.model = parse_combination(combo);
    c.model.rolling = law_id<ElasticPlasticRolling>;
    for (InteractionSpec* s : {&c.particle_particle, &c.particle_cylinder, &c.particle_base}) s->rolling_friction = 0.2;
    c.numerics.progress = false;
    return c;
}

/// Half the paper's geometry (cylinder 25 x 30 mm on a 65 mm base, about 100 spheres), HSD-coulomb-JKR.
ReposeConfig reduced_jkr(double w) {
    ReposeConfig c = test::reduced_case(paper_case("HSD-coulomb-JKR"));
    c.particle_particle.work_of_adhesion = w;
    c.protocol.settle_max_time = 0.6;
    return c;
}

}  // namespace

BOOST_AUTO_TEST_CASE(poured_cohesionless_fill_is_random_loose_and_gentle) {
    // Cohesionless frictional spheres poured into the cylinder: no lattice (interior Q6 < 0.1; a random
    // packing of ~2000 bonds gives ~0.02-0.05, simple cubic 0.35), an interior solid fraction between random
    // loose packing of frictional spheres, 0.55 (Onoda & Liniger 1990, PRL 64:2727; Silbert 2010, Soft
    // Matter 6:2918, mu -> inf) and random close packing, 0.64 (Scott & Kilgour 1969, J Phys D 2:863), and
    // no impact beyond 15 % of a radius. The layered fill of a cohesive combination keeps its lattice
    // (Q6 > 0.2): the measure sees what the pour removes.
    ReposeConfig c = paper_case("HSD-coulomb-constant");
    c.particle_particle.force_fraction = 0;
    c.numerics.benchmark_steps = 1;  // stop after the fill
    const ReposeResult r = run_repose(c);
    BOOST_TEST_MESSAGE("poured, cohesionless: " << r.particles_inserted << " spheres, solid fraction " << r.packing.solid_fraction
                                                << ", Q6 " << r.packing.order_q6 << " (" << r.packing.interior_bonds << " bonds), "
                                                << "coordination " << r.packing.coordination << ", peak overlap "
                                                << r.fill_peak_overlap_fraction << ", fill " << r.fill_time << " s");
    BOOST_TEST(r.packing.order_q6 < 0.1);
    BOOST_TEST(r.packing.solid_fraction > 0.55);
    BOOST_TEST(r.packing.solid_fraction < 0.64);
    BOOST_TEST(r.fill_peak_overlap_fraction < 0.15);
    // the inlet fed at its rate: the pour lasted at least the generated mass / rate
    BOOST_TEST(r.fill_time >= r.packing.mass_kg / c.protocol.pour_rate);

    ReposeConfig layered = paper_case("HSD-mindlin-JKR");
    layered.protocol.fill = FillMethod::layers;
    layered.numerics.benchmark_steps = 1;
    const ReposeResult l = run_repose(layered);
    BOOST_TEST_MESSAGE("layered, JKR: Q6 " << l.packing.order_q6 << ", solid fraction " << l.packing.solid_fraction);
    BOOST_TEST(l.packing.order_q6 > 0.2);
}

BOOST_AUTO_TEST_CASE(poured_jkr_fill_is_random_and_stands_as_a_column) {
    // HSD-mindlin-JKR at Table 3's w = 9.5 J/m^2 (Bond number ~33): the poured fill is random (Q6 < 0.1;
    // a low density is physical at this Bond number, so only its order is tested), its impacts stay below
    // 15 % of a radius, and after the lift it stands: heap_state standing_column, not collapsed.
    const ReposeResult r = run_repose(paper_case("HSD-mindlin-JKR"));
    BOOST_TEST_MESSAGE("poured, JKR: solid fraction " << r.packing.solid_fraction << ", Q6 " << r.packing.order_q6 << ", peak overlap "
                                                      << r.fill_peak_overlap_fraction << "; " << to_string(r.heap.state) << ", H "
                                                      << r.heap.height * 1e3 << " mm, flatness " << r.heap.flatness);
    BOOST_TEST(r.packing.order_q6 < 0.1);
    BOOST_TEST(r.fill_peak_overlap_fraction < 0.15);
    BOOST_TEST(to_string(r.heap.state) == "standing_column");
    BOOST_TEST(!r.heap.collapsed);
    BOOST_TEST(r.settle_time.size() == r.settle_height.size());
    BOOST_TEST(!r.settle_height.empty());
}

BOOST_AUTO_TEST_CASE(weak_cohesion_makes_a_heap_stronger_a_sagged_column) {
    // Reduced case, HSD-coulomb-JKR: w = 0.4 J/m^2 flows out into a heap; w = 1.5 J/m^2 keeps the column's
    // shape (a flat top, 4 % of the particles outside the footprint) but loses more than a tenth of its
    // height (measured: 0.73 of the fill): a sagged column. Same seed, same numbers: the rerun is bit-identical.
    const ReposeResult heap = run_repose(reduced_jkr(0.4));
    const ReposeResult sag = run_repose(reduced_jkr(1.5));
    const ReposeResult again = run_repose(reduced_jkr(1.5));
    for (const auto* r : {&heap, &sag})
        BOOST_TEST_MESSAGE(to_string(r->heap.state) << ": H " << r->heap.height * 1e3 << " mm, flatness " << r->heap.flatness
                                                    << ", outside " << r->heap.outside_footprint_fraction);
    BOOST_TEST(to_string(heap.heap.state) == "heap");
    BOOST_TEST(heap.heap.collapsed);
    BOOST_TEST(to_string(sag.heap.state) == "sagged_column");
    BOOST_TEST(!sag.heap.collapsed);
    BOOST_TEST(again.steps == sag.steps);
    BOOST_TEST((again.position == sag.position));
    BOOST_TEST((again.fill_position == sag.fill_position));
}

BOOST_AUTO_TEST_CASE(parallel_bonds_hold_a_column_or_break_into_a_heap) {
    // Reduced case, HSD-coulomb-bond, bonds formed between the settled fill's touching particles. A grain's
    // weight over a bond's section is m g / (pi R^2) = 87 Pa: bonds of 10 Pa break under it and the fill flows
    // out like a cohesionless one (a heap, most bonds broken); bonds of 1 MPa hold a column a few grains
    // high many times over (a standing column, none broken).
    const auto bonded = [](double strength) {
        ReposeConfig c = test::reduced_case(paper_case("HSD-coulomb-bond"));
        c.particle_particle.bond_tensile_strength = strength;
        c.particle_particle.bond_shear_strength = strength;
        c.protocol.settle_max_time = 0.6;
        return run_repose(c);
    };
    const ReposeResult weak = bonded(10), strong = bonded(1e6);
    for (const auto* r : {&weak, &strong})
        BOOST_TEST_MESSAGE(to_string(r->heap.state) << ": bonds formed " << r->bonds_formed << ", intact " << r->bonds_intact
                                                    << ", H " << r->heap.height * 1e3 << " mm");
    BOOST_TEST(weak.bonds_formed > 100);
    BOOST_TEST(strong.bonds_formed == weak.bonds_formed);  // the same fill: the bonds form after it
    BOOST_TEST(to_string(weak.heap.state) == "heap");
    BOOST_TEST(weak.bonds_intact < weak.bonds_formed / 2);
    BOOST_TEST(to_string(strong.heap.state) == "standing_column");
    BOOST_TEST(strong.bonds_intact == strong.bonds_formed);
}

BOOST_AUTO_TEST_CASE(bad_fill_fields_are_refused_by_name) {
    auto refused = [](const nlohmann::json& j, const std::string& field) {
        try {
            config_from_json(j);
        } catch (const std::invalid_argument& e) {
            BOOST_TEST_MESSAGE("refused: " << e.what());
            return std::string(e.what()).find(field) != std::string::npos;
        }
        return false;
    };
    BOOST_TEST(refused({{"protocol", {{"fill", "sand"}}}}, "protocol.fill"));
    BOOST_TEST(refused({{"protocol", {{"fill", 3}}}}, "protocol.fill"));
    BOOST_TEST(refused({{"protocol", {{"pour_rate", -1.0}}}}, "protocol.pour_rate"));
    BOOST_TEST(refused({{"protocol", {{"pour_rate", 0.0}}}}, "protocol.pour_rate"));
    BOOST_TEST(refused({{"protocol", {{"pour_drop_height", 1.0}}}}, "protocol.pour_drop_height"));
    BOOST_TEST(refused({{"protocol", {{"pour_speed", -0.1}}}}, "protocol.pour_speed"));
    BOOST_TEST(refused({{"protocol", {{"fill_max_time", 0.0}}}}, "protocol.fill_max_time"));
    BOOST_TEST(to_string(config_from_json({{"protocol", {{"fill", "layers"}}}}).protocol.fill) == std::string("layers"));
    // a value of the wrong type names its field (issue 14's examples)
    BOOST_TEST(refused({{"combo", 5}}, "combo = 5 must be a string"));
    BOOST_TEST(refused({{"rolling", 7}}, "rolling = 7 must be a string"));
    BOOST_TEST(refused({{"numerics", {{"threads", "two"}}}}, "numerics.threads = \"two\" must be an integer"));
    BOOST_TEST(refused({{"numerics", {{"progress", 3}}}}, "numerics.progress = 3 must be true or false"));
    BOOST_TEST(refused({{"protocol", {{"pour_rate", "fast"}}}}, "protocol.pour_rate = \"fast\" must be a number in (0, 10] kg/s"));
    // issue 14's examples: an absurd stiffness is outside a solid's plausible range (Ashby's charts); a plausible
    // but diamond-stiff particle makes dt so small that the run-length guard refuses it before it starts, naming
    // the field and the step estimate (Hertz: t_c ~ E^(-2/5), so 1.2e12 Pa needs ~2.7x the steps of 1e11 Pa)
    BOOST_TEST(refused({{"particle", {{"young", 1e300}}}}, "particle.young = 1e+300 is outside the allowed range [1e4, 1.2e12]"));
    ReposeConfig stiff;
    stiff.particle.young = 1.2e12;
    try {
        run_repose(stiff);
        BOOST_TEST(false);
    } catch (const InvalidParameter& e) {
        BOOST_TEST_MESSAGE("refused: " << e.what());
        BOOST_TEST(std::string(e.what()).rfind("particle.young = 1200000000000.0 makes this run too long", 0) == 0u, e.what());
        BOOST_TEST(std::string(e.what()).find("--allow-long") != std::string::npos);
    }
    ReposeConfig allowed = stiff;
    allowed.numerics.max_steps = 1e9;  // what --allow-long does, within reach: the plan passes the guard
    BOOST_CHECK_NO_THROW(check_run_length(allowed, plan_run(allowed)));
    BOOST_TEST(refused({{"geometry", {{"particle_diameter", 1e-9}}}}, "geometry.particle_diameter = 1e-09"));
    // the paper's case is far inside the guard: its caps allow 7.3 s, ~370 000 steps at the Hertz step
    BOOST_TEST(protocol_time_bound(ReposeConfig()) == 5 + 2 * 0.3 + 0.12 / 0.1 + 0.5, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(protocol_time_bound(ReposeConfig()) / automatic_time_step(ReposeConfig()) < 1e6);
    // a pour too slow to fill in the time allowed stops with a diagnosis naming the field
    ReposeConfig slow = reduced_jkr(0.4);
    slow.protocol.pour_rate = 1e-4;
    slow.protocol.fill_max_time = 0.05;
    try {
        run_repose(slow);
        BOOST_TEST(false);
    } catch (const Unstable& e) {
        BOOST_TEST(std::string(e.what()).find("protocol.fill_max_time") != std::string::npos);
    }
}
