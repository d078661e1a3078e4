// `soildem force-curve`: drives one contact through a prescribed history by calling the Combination's force
// function directly (no equations of motion), and writes the force along the path as CSV and a gnuplot PNG.
//
//   --path normal      s: from a gap beyond the cohesion's reach -> --max-overlap (load), -> unload-to * max
//                      (unload), -> max (reload), -> a gap beyond the reach again (pull apart).
//   --path tangential  s: 0 -> --max-overlap (preload, not plotted), then held; the tangential displacement
//                      delta (along y) goes 0 -> +A (forward), +A -> -A (back), -A -> +A (forward again).
// Each step moves s (or delta) by a tiny increment ds; the rate |s_dot| (or |v_t|) is --speed and the step's
// dt = ds / speed, so rate-dependent parts (dashpots) see a consistent history. A parallel bond forms when the
// path first comes within bond_formation_gap and adds its force (column `bonded`) until it breaks.
#include "commands.hpp"
#include "common.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <vector>

namespace soildem::cli {

namespace {

struct ForceCurveOptions {
    ContactOptions contact;
    std::string path = "normal";
    double max_overlap = 0;     // 0: 8 % of R*
    double unload_to = 0.5;     // fraction of max_overlap
    double max_tangential = 0;  // 0: 1.5 mu_s max_overlap
    int steps = 2000;           // steps per max_overlap (or per amplitude)
    std::string out, png;
};

struct Row {
    std::string leg;
    double s, s_dot, delta, normal, tangential;
    bool touching, bonded;
};

struct Leg {
    std::string name;
    double from, to;
};

struct Curve {
    std::string model;
    double max_overlap = 0, amplitude = 0, range = 0;
    std::vector<Row> rows;
};

template <class Model>
Curve drive(const ContactSetup& c, const ForceCurveOptions& o) {
    const PairMaterial mat = c.pair_material();
    const PairGeometry geo = c.pair_geometry();
    const typename Model::Params params = Model::make(mat, geo, c.spec);
    typename Model::History history{};
    Curve curve;
    curve.model = to_string(c.model);
    curve.range = Model::range(params);
    const double s_max = o.max_overlap > 0 ? o.max_overlap : 0.08 * geo.radius_eff;
    curve.max_overlap = s_max;
    const double speed = c.v_normal;
    const double ds = s_max / o.steps;

    Kinematics k;
    k.n = Vec3::UnitX();
    bool bond_formed = false;  // a parallel bond forms once, when the path first comes within bond_formation_gap
    auto eval = [&](const std::string& leg, double delta) {
        if constexpr (Model::has_bond)
            if (!bond_formed && k.s >= -c.spec.bond_formation_gap) {
                Model::form_bond(history, k);
                bond_formed = true;
            }
        const bool bonded = Model::bonded(history);
        const bool in_reach = bonded || k.s > -curve.range - 1e-12;
        ContactForce f = in_reach ? Model::force(params, history, k) : ContactForce{};
        if (!in_reach) history = {};
        bool bond_carries = false;
        if constexpr (Model::has_bond)
            if (bonded) {  // the bond beside the contact; no spin, so its mid-gap contact point moves as k says
                const ParallelBond::Motion m{.k = k};
                const BondForce b = Model::bond(params, history, m);
                f.normal += b.normal;
                f.tangential += b.tangential;
                bond_carries = b.bonded;
            }
        curve.rows.push_back({leg, k.s, k.s_dot, delta, f.normal, f.tangential.y(), f.touching, bond_carries});
    };
    // Moves s (normal) or delta (tangential) linearly from `from` to `to` in steps of at most ds.
    auto run_leg = [&](const Leg& leg, bool normal, double& delta, double ds) {
        const double length = std::abs(leg.to - leg.from);
        if (length == 0) return;
        const long n = std::max(1L, static_cast<long>(std::ceil(length / ds)));
        const double step = (leg.to - leg.from) / n, sign = step > 0 ? 1.0 : -1.0;
        k.dt = std::abs(step) / speed;
        for (long i = 1; i <= n; ++i) {
            const double x = leg.from + step * i;
            if (normal) {
                k.s = x;
                k.s_dot = sign * speed;
                k.v_t = Vec3::Zero();
            } else {
                delta = x;
                k.s_dot = 0;
                k.v_t = Vec3(0, sign * speed, 0);
            }
            eval(leg.name, delta);
        }
    };

    double delta = 0;
    if (o.path == "normal") {
        const double gap = -(curve.range + 0.1 * s_max);
        k.s = gap;
        k.s_dot = speed;
        k.dt = ds / speed;
        eval("load", 0);
        const Leg legs[] = {{"load", gap, s_max},
                            {"unload", s_max, o.unload_to * s_max},
                            {"reload", o.unload_to * s_max, s_max},
                            {"pull apart", s_max, gap}};
        for (const Leg& leg : legs) run_leg(leg, true, delta, ds);
    } else {
        const double amplitude = o.max_tangential > 0 ? o.max_tangential : 1.5 * c.spec.friction_static * s_max;
        curve.amplitude = amplitude;
        run_leg({"preload", 0, s_max}, true, delta, ds);
        k.s = s_max;
        const Leg legs[] = {{"forward", 0, amplitude}, {"back", amplitude, -amplitude}, {"forward again", -amplitude, amplitude}};
        // the tangential legs are stepped at the same resolution relative to their amplitude
        for (const Leg& leg : legs) run_leg(leg, false, delta, amplitude / o.steps);
    }
    return curve;
}

std::string curve_csv(const Curve& c) {
    std::ostringstream out;
    out << "leg,overlap_m,overlap_rate_m_s,tangential_displacement_m,normal_force_N,tangential_force_N,touching,bonded\n";
    for (const Row& r : c.rows)
        out << r.leg << ',' << format_number(r.s) << ',' << format_number(r.s_dot) << ',' << format_number(r.delta) << ','
            << format_number(r.normal) << ',' << format_number(r.tangential) << ',' << (r.touching ? 1 : 0) << ','
            << (r.bonded ? 1 : 0) << '\n';
    return out.str();
}

std::string gnuplot_quote(const std::string& s) {
    std::string out = "'";
    for (char ch : s) out += ch == '\'' ? std::string("''") : std::string(1, ch);
    return out + "'";
}

// A double-quoted gnuplot string (backslash escapes are interpreted, so "\n" breaks the line).
std::string gnuplot_double_quote(const std::string& s) {
    std::string out = "\"";
    for (char ch : s) {
        if (ch == '\n') out += "\\n";
        else if (ch == '"' || ch == '\\') out += std::string("\\") + ch;
        else out += ch;
    }
    return out + "\"";
}

void write_png(const Curve& c, const ContactSetup& setup, const ForceCurveOptions& o) {
    namespace fs = std::filesystem;
    std::string dir_template = (fs::temp_directory_path() / "soildem-force-curve-XXXXXX").string();
    if (!mkdtemp(dir_template.data())) throw std::runtime_error("cannot create a temporary directory for gnuplot");
    const fs::path dir = dir_template;
    struct Cleanup {
        fs::path dir;
        ~Cleanup() {
            std::error_code ec;
            fs::remove_all(dir, ec);
        }
    } cleanup{dir};

    const bool normal = o.path == "normal";
    // one data block per leg (separated by two blank lines, gnuplot's `index`), in um and mN
    std::ostringstream data;
    std::vector<std::string> legs;
    for (const Row& r : c.rows) {
        if (!normal && r.leg == "preload") continue;
        if (legs.empty() || legs.back() != r.leg) {
            if (!legs.empty()) data << "\n\n";
            legs.push_back(r.leg);
        }
        if (normal) data << r.s * 1e6 << ' ' << r.normal * 1e3 << '\n';
        else data << r.delta * 1e6 << ' ' << -r.tangential * 1e3 << '\n';
    }
    const fs::path data_file = dir / "curve.dat", script_file = dir / "curve.gp";
    write_file_atomically(data_file.string(), data.str());

    std::ostringstream title;
    title << c.model << (setup.second ? ", sphere-sphere" : ", sphere-wall") << ": E = " << format_number(setup.first.material.young)
          << " Pa, nu = " << format_number(setup.first.material.poisson) << ", R = " << format_number(setup.first.radius)
          << " m, eps = " << format_number(setup.spec.restitution);
    std::ostringstream sub;
    if (const std::string cohesion = parameter_summary(info(setup.model.cohesion), setup.spec); !cohesion.empty())
        sub << cohesion << ", ";
    if (!normal)
        sub << "mu_s = " << format_number(setup.spec.friction_static) << ", mu_d = "
            << format_number(setup.spec.friction_dynamic) << ", held overlap " << format_number(c.max_overlap) << " m, ";
    sub << "rate " << format_number(setup.v_normal) << " m/s";
    // a long parameter list (the bond's nine fields) wraps after a ", " once a line passes 80 characters
    std::string wrapped;
    std::size_t line = 0;
    for (const char ch : sub.str()) {
        if (ch == ' ' && line > 80 && !wrapped.empty() && wrapped.back() == ',') {
            wrapped += '\n';
            line = 0;
            continue;
        }
        wrapped += ch;
        ++line;
    }

    std::ostringstream gp;
    gp << "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n"
          "  set terminal pngcairo size 1000,680 enhanced font 'DejaVu Sans,12'\n"
          "} else {\n"
          "  set terminal png size 1000,680\n"
          "}\n"
       << "set output " << gnuplot_quote(o.png + ".tmp") << "\n"
       << "set title " << gnuplot_double_quote(title.str() + "\n" + wrapped) << " noenhanced\n"
       << "set grid\nset xzeroaxis lt -1\nset yzeroaxis lt -1\nset key top left box opaque\n";
    if (normal)
        gp << "set xlabel 'overlap s [um]  (< 0: gap)'\nset ylabel 'normal force F_n [mN]  (> 0 repulsive)'\n";
    else
        gp << "set xlabel 'tangential displacement delta [um]'\nset ylabel 'tangential force resisting delta, -F_t [mN]'\n";
    gp << "plot ";
    const char* colors[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e"};
    for (std::size_t i = 0; i < legs.size(); ++i)
        gp << (i ? ", \\\n     " : "") << gnuplot_quote(data_file.string()) << " index " << i
           << " with lines lw " << std::max(1.5, 4.5 - 1.0 * i)  // later legs thinner: retraced paths stay visible
           << " lc rgb '" << colors[i % 5] << "' title " << gnuplot_quote(legs[i]);
    gp << "\nunset output\n";
    write_file_atomically(script_file.string(), gp.str());

    const std::string command = "gnuplot " + gnuplot_quote(script_file.string()) + " 2>&1";
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) throw std::runtime_error("cannot run gnuplot");
    std::string messages;
    char buf[512];
    while (std::fgets(buf, sizeof buf, pipe)) messages += buf;
    const int status = pclose(pipe);
    if (status != 0 || !fs::exists(o.png + ".tmp")) {
        std::error_code ec;
        fs::remove(o.png + ".tmp", ec);
        throw std::runtime_error("gnuplot failed to write " + o.png +
                                 (messages.empty() ? std::string(" (is gnuplot installed? apt-get install gnuplot-nox)")
                                                   : ": " + messages));
    }
    commit_tmp_file(o.png);
}

void run(ForceCurveOptions& o) {
    const ContactSetup c = o.contact.resolve();
    if (o.path != "normal" && o.path != "tangential")
        throw InvalidParameter("path = '" + o.path + "' is not one of normal | tangential");
    require(o.max_overlap >= 0 && std::isfinite(o.max_overlap), "max-overlap", o.max_overlap, "[0, inf) m (0: 8% of R*)");
    require(o.unload_to >= 0 && o.unload_to < 1, "unload-to", o.unload_to, "[0, 1) (fraction of max-overlap)");
    require(o.max_tangential >= 0 && std::isfinite(o.max_tangential), "max-tangential", o.max_tangential,
            "[0, inf) m (0: 1.5 mu_s max-overlap)");
    require(o.steps >= 10 && o.steps <= 10000000, "steps", o.steps, "[10, 1e7]");
    if (o.path == "tangential" && info(c.model.tangential).is_none)
        throw InvalidParameter("--path tangential needs a tangential law (--tangential, see `soildem laws`)");

    const Curve curve = dispatch(c.model, [&]<class Model>() { return drive<Model>(c, o); });
    const std::string csv = curve_csv(curve);
    if (!o.out.empty()) write_file_atomically(o.out, csv);
    if (!o.png.empty()) write_png(curve, c, o);
    if (o.out.empty() && o.png.empty()) {
        std::cout << csv;
        return;
    }
    double fmax = 0, fmin = 0, tmax = 0;
    for (const Row& r : curve.rows) {
        fmax = std::max(fmax, r.normal);
        fmin = std::min(fmin, r.normal);
        if (r.leg != "preload") tmax = std::max(tmax, std::abs(r.tangential));
    }
    std::cout << "model                   " << curve.model << '\n'
              << "path                    " << o.path << '\n'
              << "rows                    " << curve.rows.size() << '\n'
              << "max_overlap_m           " << format_number(curve.max_overlap) << '\n'
              << "max_normal_force_N      " << format_number(fmax) << '\n'
              << "min_normal_force_N      " << format_number(fmin) << '\n';
    if (o.path == "tangential")
        std::cout << "amplitude_m             " << format_number(curve.amplitude) << '\n'
                  << "max_tangential_force_N  " << format_number(tmax) << '\n';
    if (!o.out.empty()) std::cout << "csv                     " << o.out << '\n';
    if (!o.png.empty()) std::cout << "png                     " << o.png << '\n';
}

}  // namespace

void add_force_curve_command(CLI::App& app) {
    auto* cmd = app.add_subcommand("force-curve",
                                   "Drive one contact through load-unload-reload-pull-apart (or a tangential "
                                   "forward-back-forward path) and write F(s) as CSV and PNG");
    auto o = std::make_shared<ForceCurveOptions>();
    o->contact.add_to(cmd, ContactOptions::Kinematics::PathRate);
    const std::string g = "Path";
    o->contact.add(cmd, "path", o->path, "normal: F_n(s) load/unload/reload/pull apart; tangential: F_t(delta) at "
                                         "fixed overlap")->group(g)->check(CLI::IsMember({"normal", "tangential"}));
    o->contact.add(cmd, "max-overlap", o->max_overlap, "largest overlap [m] (0: 8% of R*)")->group(g);
    o->contact.add(cmd, "unload-to", o->unload_to, "unload down to this fraction of --max-overlap")->group(g);
    o->contact.add(cmd, "max-tangential", o->max_tangential, "tangential amplitude [m] (0: 1.5 mu_s max-overlap)")->group(g);
    o->contact.add(cmd, "steps", o->steps, "steps per --max-overlap (and per tangential amplitude)")->group(g);
    o->contact.add(cmd, "out", o->out, "write the curve to this CSV file (none and no --png: CSV on stdout)")->group(g);
    o->contact.add(cmd, "png", o->png, "plot the curve with gnuplot into this PNG file")->group(g);
    cmd->callback([o] { run(*o); });
}

}  // namespace soildem::cli
