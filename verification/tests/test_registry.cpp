// The table from names to laws (laws.hpp), the rule derived from the laws' traits and the parameter table
// (parameters.cpp), against the seed paper: Table 2's 17 combinations (ids and laws as printed) and the
// rules it states (section 1: Mindlin-Deresiewicz "works only with the Hertz model"; Table 2 offers JKR only
// with HSD). Also that the compiled side and the run-time side are one table.
#define BOOST_TEST_MODULE registry
#include <boost/test/unit_test.hpp>

#include "contact_laws/parameters.hpp"
#include "contact_laws/registry.hpp"

#include <cmath>
#include <set>
#include <vector>

using namespace soildem;

namespace {
// The seed's Table 2, as printed (Mudarisov et al. 2025): id, normal, tangential, cohesion.
const std::vector<std::array<std::string, 4>> kTable2{
    {"1.1.1", "LSD", "linear", "constant"}, {"1.1.2", "LSD", "linear", "linear"},
    {"1.2.1", "LSD", "coulomb", "constant"}, {"1.2.2", "LSD", "coulomb", "linear"},
    {"2.1.1", "HLS", "linear", "constant"}, {"2.1.2", "HLS", "linear", "linear"},
    {"2.2.1", "HLS", "coulomb", "constant"}, {"2.2.2", "HLS", "coulomb", "linear"},
    {"3.1.1", "HSD", "linear", "constant"}, {"3.1.2", "HSD", "linear", "linear"}, {"3.1.3", "HSD", "linear", "JKR"},
    {"3.2.1", "HSD", "coulomb", "constant"}, {"3.2.2", "HSD", "coulomb", "linear"}, {"3.2.3", "HSD", "coulomb", "JKR"},
    {"3.3.1", "HSD", "mindlin", "constant"}, {"3.3.2", "HSD", "mindlin", "linear"}, {"3.3.3", "HSD", "mindlin", "JKR"}};

ModelChoice at(std::size_t n, std::size_t t, std::size_t c, std::size_t r) {
    return {NormalId{static_cast<std::uint8_t>(n)}, TangentialId{static_cast<std::uint8_t>(t)},
            CohesionId{static_cast<std::uint8_t>(c)}, RollingId{static_cast<std::uint8_t>(r)}};
}
template <class F>
void for_each_choice(F f) {
    for (std::size_t n = 0; n < NormalLaws::size; ++n)
        for (std::size_t t = 0; t < TangentialLaws::size; ++t)
            for (std::size_t c = 0; c < CohesionLaws::size; ++c)
                for (std::size_t r = 0; r < RollingLaws::size; ++r) f(at(n, t, c, r));
}
}  // namespace

BOOST_AUTO_TEST_CASE(table2_combinations_are_the_papers) {
    const auto& rows = paper_combinations();
    BOOST_TEST_REQUIRE(rows.size() == kTable2.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const auto& [id, n, t, c] = kTable2[i];
        BOOST_TEST(rows[i].id == id);
        BOOST_TEST(rows[i].name == n + "-" + t + "-" + c);
        BOOST_TEST((parse_combination(id) == rows[i].choice));
        BOOST_TEST(paper_id(rows[i].choice) == id);
    }
}

BOOST_AUTO_TEST_CASE(rules_are_the_papers_and_one_table) {
    // Section 1 and Tables 1-2: Mindlin-Deresiewicz only with the Hertzian normal model, JKR with normal models
    // 2 or 3 (HLS, HSD), EEPA and the hysteretic spring with adhesion with model 2 (HLS).
    std::size_t compiled = 0;
    for_each_choice([&](const ModelChoice& c) {
        const bool hsd = c.normal == law_id<HertzSpringDashpot>, hls = c.normal == law_id<HystereticLinearSpring>;
        const bool refused = (c.tangential == law_id<MindlinDeresiewicz> && !hsd) ||
                             (c.cohesion == law_id<ParallelBond> && !hsd) ||
                             (c.cohesion == law_id<JohnsonKendallRoberts> && !hsd && !hls) ||
                             ((c.cohesion == law_id<EdinburghElastoPlasticAdhesion> ||
                               c.cohesion == law_id<HystereticSpringAdhesion>) && !hls);
        BOOST_TEST(broken_rule(c).has_value() == refused, to_string(c));
        if (broken_rule(c)) {
            BOOST_CHECK_THROW(dispatch(c, []<class M>() { return M::name(); }), IncompatibleModel);
            return;
        }
        ++compiled;
        // the compiled model at the choice's position is the one the name says
        BOOST_TEST(dispatch(c, []<class M>() { return M::name(); }) == to_string(c));
        BOOST_TEST((parse_combination(to_string(c)) == c), to_string(c));
    });
    // 3 x 4 x 7 x 3 = 252 choices; compiled: LSD 3 tangential x 3 cohesions, HLS 3 x 6, HSD 4 x 5, each x 3
    // rolling = (9 + 18 + 20) x 3 = 141.
    BOOST_TEST(compiled == 141u);
    BOOST_TEST(compatibility_rules().size() == 5u);
    BOOST_TEST(normal_rule_text(MindlinDeresiewicz::info).find("requires the Hertzian normal model (HSD)") !=
               std::string::npos);
    BOOST_TEST(normal_rule_text(JohnsonKendallRoberts::info).find("requires the hysteretic or Hertzian normal model "
                                                                  "(HLS or HSD)") != std::string::npos);
    // beyond Table 2: JKR on HLS (2.1.3, 2.2.3), parallel bond on HSD (3.x.4), EEPA (2.1.5, 2.2.5),
    // HSCM-adhesion (2.1.6, 2.2.6)
    std::vector<std::string> ids;
    for (const auto& row : table1_combinations()) ids.push_back(row.id);
    BOOST_TEST((ids == std::vector<std::string>{"2.1.3", "2.1.5", "2.1.6", "2.2.3", "2.2.5", "2.2.6", "3.1.4", "3.2.4", "3.3.4"}));
    BOOST_TEST(paper_combinations().size() == 17u);
    BOOST_TEST((parse_combination("2.2.5") == ModelChoice{law_id<HystereticLinearSpring>, law_id<CoulombLimit>,
                                                          law_id<EdinburghElastoPlasticAdhesion>, law_id<NoRolling>}));
}

BOOST_AUTO_TEST_CASE(every_law_parameter_is_a_field_and_every_field_is_read) {
    std::set<std::string> declared;
    const auto collect = [&](const LawInfo& law) {
        for (const std::string& w : parameter_names(law)) {
            BOOST_TEST(find_interaction_field(w) != nullptr, law.name << " reads unknown field " << w);
            declared.insert(w);
        }
        if (*law.strength) {
            const auto* f = find_interaction_field(law.strength);
            BOOST_TEST_REQUIRE(f != nullptr);
            BOOST_TEST(f->grid.size() >= 3u, law.name << ": its strength field has a calibration grid");
        }
    };
    for (const LawInfo& l : slot_laws<Slot::Normal>) collect(l);
    for (const LawInfo& l : slot_laws<Slot::Tangential>) collect(l);
    for (const LawInfo& l : slot_laws<Slot::Cohesion>) collect(l);
    for (const LawInfo& l : slot_laws<Slot::Rolling>) collect(l);
    collect(AddedCohesion::info);
    for (const auto& f : interaction_fields()) {
        BOOST_TEST(declared.count(f.name) == 1u, f.name << " is read by no law");
        BOOST_TEST(!laws_reading(f.name).empty());
    }
}

BOOST_AUTO_TEST_CASE(parameter_table_validates_every_number_field) {
    const InteractionSpec defaults;
    BOOST_CHECK_NO_THROW(validate(defaults, "contact"));
    for (const auto& f : interaction_fields()) {
        if (!f.number) continue;
        for (const double bad : {std::nan(""), -kInfinity, kInfinity, -1.0}) {
            InteractionSpec s;
            s.*(f.number) = bad;
            try {
                validate(s, "contact");
                BOOST_ERROR(f.name << " = " << bad << " was accepted");
            } catch (const InvalidParameter& e) {
                // one line naming the field as written, its value and the allowed range
                BOOST_TEST(std::string(e.what()).find(std::string("contact.") + f.name + " = ") == 0u, e.what());
                BOOST_TEST(std::string(e.what()).find(allowed_text(f)) != std::string::npos, e.what());
            }
        }
    }
    InteractionSpec s;
    s.friction_dynamic = s.friction_static + 0.1;  // mu_d above mu_s
    BOOST_CHECK_THROW(validate(s, "contact"), InvalidParameter);
    BOOST_TEST(allowed_text(*find_interaction_field("friction_dynamic")) == "[0, friction_static]");
    BOOST_TEST(allowed_text(*find_interaction_field("stiffness")) == "[0, inf) N/m (0 = from E*L)");
}
