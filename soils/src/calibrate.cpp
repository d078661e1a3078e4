#include "calibrate.hpp"

#include "repose/output.hpp"
#include "repose/repose.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <sstream>
#include <thread>

namespace soildem {

std::pair<std::string, std::vector<double>> calibration_grid(CohesionId c) {
    const char* strength = info(c).strength;  // the law's strength field and that field's grid
    if (!*strength) return {"", {}};
    return {strength, find_interaction_field(strength)->grid};
}

namespace {
double& field(InteractionSpec& s, const std::string& name) { return s.*(find_interaction_field(name)->number); }
}  // namespace

std::vector<CalibrationCurve> calibration_curves(const ReposeConfig& base, const std::vector<ModelChoice>& models,
                                                 unsigned long seed, int jobs) {
    std::vector<CalibrationCurve> curves;
    struct Job {
        std::size_t curve, point;
    };
    std::vector<Job> todo;
    for (const ModelChoice& m : models) {
        const auto [name, grid] = calibration_grid(m.cohesion);
        CalibrationCurve c;
        c.id = paper_id(m);
        c.combination = to_string(m);
        c.parameter = name;
        c.values = grid;
        c.angles.assign(grid.size(), NAN);
        for (std::size_t k = 0; k < grid.size(); ++k) todo.push_back({curves.size(), k});
        curves.push_back(c);
    }
    std::atomic<std::size_t> next{0};
    std::mutex lock;
    std::exception_ptr failure;
    auto worker = [&] {
        for (std::size_t t; (t = next++) < todo.size();) {
            try {
                ReposeConfig c = base;
                const ModelChoice m = models[todo[t].curve];
                c.model = m;
                c.model.rolling = base.model.rolling;
                c.seed = seed;
                c.numerics.threads = 1;
                CalibrationCurve& curve = curves[todo[t].curve];
                field(c.particle_particle, curve.parameter) = curve.values[todo[t].point];
                const double angle = run_repose(c).heap.angle_height_deg;
                std::lock_guard<std::mutex> g(lock);
                curve.angles[todo[t].point] = angle;
                std::fprintf(stderr, "calibrate: %s %s = %g -> %.1f deg (%zu/%zu)\n", curve.combination.c_str(),
                             curve.parameter.c_str(), curve.values[todo[t].point], angle, t + 1, todo.size());
            } catch (...) {
                std::lock_guard<std::mutex> g(lock);
                if (!failure) failure = std::current_exception();
                return;
            }
        }
    };
    std::vector<std::thread> pool;
    for (int k = 0; k < jobs; ++k) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
    if (failure) std::rethrow_exception(failure);
    return curves;
}

namespace {
struct Interpolant {
    const std::vector<double>* x;
    std::vector<double> y;  // monotone
    double target;
};
double residual(double v, void* p) {
    const auto* f = static_cast<const Interpolant*>(p);
    const auto& x = *f->x;
    std::size_t k = 1;
    while (k + 1 < x.size() && v > x[k]) ++k;
    const double w = (v - x[k - 1]) / (x[k] - x[k - 1]);
    return f->y[k - 1] + w * (f->y[k] - f->y[k - 1]) - f->target;
}
}  // namespace

CalibrationEntry calibrate(const CalibrationCurve& c, double target) {
    CalibrationEntry e;
    if (c.values.size() < 2) return e;
    Interpolant f{&c.values, c.angles, target};
    for (std::size_t k = 1; k < f.y.size(); ++k) f.y[k] = std::max(f.y[k], f.y[k - 1]);  // monotone envelope
    if (target < f.y.front() || target > f.y.back()) return e;
    // bracket: the first grid interval whose ends straddle the target
    std::size_t k = 1;
    while (k < f.y.size() && f.y[k] < target) ++k;
    double lo = c.values[k - 1], hi = c.values[std::min(k, f.y.size() - 1)];
    if (f.y[k - 1] == target) {
        e.reachable = true;
        e.value = lo;
        return e;
    }
    gsl_function fn{&residual, &f};
    gsl_root_fsolver* s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    gsl_set_error_handler_off();
    if (gsl_root_fsolver_set(s, &fn, lo, hi) == GSL_SUCCESS) {
        for (int i = 0; i < 100; ++i) {
            gsl_root_fsolver_iterate(s);
            lo = gsl_root_fsolver_x_lower(s);
            hi = gsl_root_fsolver_x_upper(s);
            if (gsl_root_test_interval(lo, hi, 0, 1e-10) == GSL_SUCCESS) break;
        }
        e.reachable = true;
        e.value = gsl_root_fsolver_root(s);
    }
    gsl_root_fsolver_free(s);
    return e;
}

void write_calibration(const std::string& dir, const std::vector<CalibrationCurve>& curves,
                       const std::vector<MeasuredCell>& cells, const std::string& scenario, double wall) {
    std::filesystem::create_directories(dir);
    std::ostringstream md, csv;
    char buf[64];
    md << "# Calibration map\n\nScenario `" << scenario << "`, seed 1, " << curves.size()
       << " combinations; wall time " << static_cast<long>(wall) << " s. For each combination the cohesion parameter "
       << "was run on a grid; the table gives the value whose angle (monotone envelope, interpolated, GSL Brent) equals "
       << "the cell's measured mean, or – when no value in the grid's physical range reaches it.\n\n"
       << "## The curves (height-method angle, deg)\n\n| id | parameter | values → angles |\n|---|---|---|\n";
    for (const auto& c : curves) {
        md << "| " << c.id << " | " << c.parameter << " | ";
        for (std::size_t k = 0; k < c.values.size(); ++k) {
            std::snprintf(buf, sizeof buf, "%g → %.1f", c.values[k], c.angles[k]);
            md << (k ? "; " : "") << buf;
        }
        md << " |\n";
    }
    md << "\n## Value matching each measured cell\n\n| id |";
    for (const auto& cell : cells) md << " " << cell.soil << " " << cell.moisture_band << " |";
    md << " cells reached |\n|---|";
    for (std::size_t k = 0; k <= cells.size(); ++k) md << "---|";
    md << "\n";
    csv << "id,combination,parameter,soil,moisture_band,reachable,value\n";
    for (const auto& c : curves) {
        md << "| " << c.id << " |";
        int reached = 0;
        for (const auto& cell : cells) {
            const CalibrationEntry e = calibrate(c, cell.angle_mean_deg);
            std::snprintf(buf, sizeof buf, "%.3g", e.value);
            md << " " << (e.reachable ? buf : "–") << " |";
            reached += e.reachable;
            csv << c.id << "," << c.combination << "," << c.parameter << "," << cell.soil << "," << cell.moisture_band << ","
                << e.reachable << "," << (e.reachable ? e.value : NAN) << "\n";
        }
        md << " " << reached << " / " << cells.size() << " |\n";
    }
    write_file_atomically(dir + "/calibration.md", md.str());
    write_file_atomically(dir + "/calibration.csv", csv.str());
}

}  // namespace soildem
