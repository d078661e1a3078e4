// `soildem collide`: one two-body collision (two spheres, or a sphere and a wall) under any law
// combination, integrated by verification/two_body; prints the collision's outcome.
#include "commands.hpp"
#include "common.hpp"

#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

namespace soildem::cli {

namespace {

struct CollideOptions {
    ContactOptions contact;
    bool json = false;
    std::string series;
    int series_every = 1;
};

std::string series_csv(const TwoBodyResult& r) {
    std::ostringstream out;
    out << "t_s,overlap_m,normal_force_N,tangential_force_N,normal_velocity_m_s,tangential_velocity_m_s,spin_rad_s\n";
    for (const Sample& s : r.series)
        out << format_number(s.t) << ',' << format_number(s.overlap) << ',' << format_number(s.normal_force) << ','
            << format_number(s.tangential_force) << ',' << format_number(s.normal_velocity) << ','
            << format_number(s.tangential_velocity) << ',' << format_number(s.spin) << '\n';
    return out.str();
}

void run(CollideOptions& o) {
    const ContactSetup c = o.contact.resolve();
    if (o.series_every < 1) throw InvalidParameter("series-every = " + std::to_string(o.series_every) + " must be >= 1");
    TwoBodySetup setup = collision_setup(c.model, c.spec, c.first, c.second, c.v_normal, c.v_tangential, c.spin);
    setup.wall = c.wall;
    setup.dt = c.dt;
    setup.record_every = o.series.empty() ? 0 : o.series_every;
    const TwoBodyResult r = run_two_body(setup);
    if (!o.series.empty()) write_file_atomically(o.series, series_csv(r));

    if (o.json) {
        print_json({{"contact_time_s", r.contact_time},
                    {"max_overlap_m", r.max_overlap},
                    {"max_normal_force_N", r.max_normal_force},
                    {"restitution", r.restitution},
                    {"tangential_restitution", r.tangential_restitution},
                    {"rebound_spin_rad_s", r.rebound_spin},
                    {"stuck", r.stuck}});
        return;
    }
    auto line = [](const char* key, const std::string& value) {
        std::cout << std::left << std::setw(24) << key << value << '\n';
    };
    auto format_number = [](double x) {  // text: 6 significant digits (--json keeps full precision)
        std::ostringstream out;
        out << std::setprecision(6) << x;
        return out.str();
    };
    line("contact_time_s", format_number(r.contact_time));
    line("max_overlap_m", format_number(r.max_overlap));
    line("max_normal_force_N", format_number(r.max_normal_force));
    line("restitution", format_number(r.restitution));
    line("tangential_restitution", format_number(r.tangential_restitution));
    line("rebound_spin_rad_s", format_number(r.rebound_spin));
    line("stuck", r.stuck ? "true" : "false");
}

}  // namespace

void add_collide_command(CLI::App& app) {
    auto* cmd = app.add_subcommand("collide", "Run one two-body collision (sphere-sphere or sphere-wall) and report it");
    auto o = std::make_shared<CollideOptions>();
    o->contact.add_to(cmd, ContactOptions::Kinematics::Collision);
    o->contact.add_flag(cmd, "json", o->json, "print only a JSON object with the results");
    o->contact.add(cmd, "series", o->series, "write the time series to this CSV file");
    o->contact.add(cmd, "series-every", o->series_every, "keep every k-th step in the series");
    cmd->callback([o] { run(*o); });
}

}  // namespace soildem::cli
