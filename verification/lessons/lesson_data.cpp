// lesson_data: writes, as CSV on stdout, the series of the lessons' figures that no `soildem` command draws
// (the scenarios are in lessons.hpp, shared with the lesson suite that asserts their numbers).
//   lesson_data rolling   a grain launched rolling at 0.1 m/s on a flat floor: none, type A and type C
//                         (mu_r = 0.05), and rolling from rest on slopes of 5 and 10 deg (mu_r = 0.1, type C;
//                         released at 1e-9 m/s down the slope, so the series' tangent is the slope's)
//   lesson_data verlet    a lasting linear contact integrated at 0.9, 0.99 and 1.1 of Verlet's stable step
//                         2 sqrt(m*/K): the vibration's energy per step
#include "lessons.hpp"

#include <cstdio>
#include <cstring>
#include <string>

using namespace soildem;
namespace ls = soildem::lessons;

namespace {

void rolling() {
    std::printf("case,t_s,x_m,v_mps,surface_speed_mps\n");
    const double r = ls::grain().radius, v0 = 0.1;
    struct Case {
        const char* name;
        RollingId law;
        double mu_r, v0, slope_deg, duration;
    };
    const Case cases[] = {{"none", law_id<NoRolling>, 0.0, v0, 0, 0.5},
                          {"A", law_id<ConstantMomentRolling>, 0.05, v0, 0, 0.5},
                          {"C", law_id<ElasticPlasticRolling>, 0.05, v0, 0, 0.5},
                          {"C slope 5 deg", law_id<ElasticPlasticRolling>, 0.1, 1e-9, 5, 0.5},
                          {"C slope 10 deg", law_id<ElasticPlasticRolling>, 0.1, 1e-9, 10, 0.5},
                          {"none slope 5 deg", law_id<NoRolling>, 0.0, 1e-9, 5, 0.5}};
    for (const Case& c : cases) {
        const auto run = run_two_body(ls::floor_run(c.law, c.mu_r, c.v0, c.v0 / r, c.slope_deg * M_PI / 180, c.duration));
        double x = 0, t_prev = 0;
        for (std::size_t i = 0; i < run.series.size(); ++i) {
            const Sample& s = run.series[i];
            x += s.tangential_velocity * (s.t - t_prev);
            t_prev = s.t;
            if (i % 10 == 0 || i + 1 == run.series.size()) std::printf("%s,%.6g,%.9g,%.9g,%.9g\n", c.name, s.t, x, s.tangential_velocity, s.spin * r);
        }
    }
}

void verlet() {
    std::printf("dt_over_dt_c,step,energy_over_initial\n");
    const auto probe = ls::held_linear_contact(1e-6, 1);
    const double dt_c = 2 * std::sqrt(probe.mass_eff / probe.stiffness);
    for (double f : {0.9, 0.99, 1.1}) {
        const auto run = ls::held_linear_contact(f * dt_c, 40);
        for (const auto& row : run.rows) std::printf("%g,%ld,%.9g\n", f, row.step, row.energy / run.rows[0].energy);
    }
}

}  // namespace

int main(int argc, char** argv) {
    const std::string what = argc > 1 ? argv[1] : "";
    if (what == "rolling") rolling();
    else if (what == "verlet") verlet();
    else {
        std::fprintf(stderr, "usage: lesson_data rolling | verlet\n");
        return 2;
    }
    return 0;
}
