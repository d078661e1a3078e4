#include "output.hpp"
#include "build_info.hpp"

#include <hdf5.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace soildem {

nlohmann::json result_json(const ReposeResult& r) {
    auto num = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); };
    nlohmann::json j;
    j["angle_height_deg"] = num(r.heap.angle_height_deg);
    j["angle_fit_deg"] = num(r.heap.angle_fit_deg);
    j["angle_fit_stderr_deg"] = num(r.heap.angle_fit_stderr_deg);
    j["angle_flank_deg"] = num(r.heap.angle_flank_deg);
    j["angle_flank_sd_deg"] = num(r.heap.angle_flank_sd_deg);
    j["flank_sectors"] = r.heap.flank_sectors;
    j["angle_apex_deg"] = num(r.heap.angle_apex_deg);
    j["angle_apex_stderr_deg"] = num(r.heap.angle_apex_stderr_deg);
    j["apex_height_m"] = num(r.heap.apex_height);
    j["angle_base_deg"] = num(r.heap.angle_base_deg);
    j["heap_base_radius_m"] = r.heap.base_radius;
    j["heap_height_m"] = r.heap.height;
    j["heap_state"] = to_string(r.heap.state);
    j["heap_flatness"] = r.heap.flatness;
    j["outside_footprint_fraction"] = r.heap.outside_footprint_fraction;
    j["fill_solid_fraction"] = r.packing.solid_fraction;
    j["fill_mass_kg"] = r.packing.mass_kg;
    j["fill_coordination"] = r.packing.coordination;
    j["fill_order_q6"] = r.packing.order_q6;
    j["fill_peak_overlap_fraction"] = r.fill_peak_overlap_fraction;
    j["design_impact_speed_m_s"] = r.design_impact_speed;
    j["fill_peak_impact_speed_m_s"] = r.fill_peak_impact_speed;
    j["heap_peak_impact_speed_m_s"] = r.heap_peak_impact_speed;
    if (r.bonds_formed >= 0) {
        j["bonds_formed"] = r.bonds_formed;
        j["bonds_intact"] = r.bonds_intact;
    }
    j["fill_time_s"] = r.fill_time;
    j["fill_settle_time_s"] = r.fill_settle_time;
    j["lift_time_s"] = r.lift_time;
    j["final_settle_time_s"] = r.final_settle_time;
    j["particles_inserted"] = r.particles_inserted;
    j["particles_on_base"] = r.particles_on_base;
    j["particles_spilled"] = r.particles_spilled;
    j["particles_carried"] = r.particles_carried;
    j["steps"] = r.steps;
    j["dt_s"] = r.dt;
    j["wall_time_s"] = r.wall_time;
    j["fill_wall_time_s"] = r.fill_wall_time;
    j["lift_wall_time_s"] = r.lift_wall_time;
    j["final_settle_wall_time_s"] = r.final_settle_wall_time;
    j["particle_steps_per_s"] = r.particle_steps_per_s;
    j["reached_base_edge"] = r.heap.reached_base_edge;
    j["collapsed"] = r.heap.collapsed;
    j["simulated_time_s"] = r.simulated_time;
    j["fill_settled"] = r.fill_settled;
    j["final_settled"] = r.final_settled;
    j["threads"] = r.threads;
    j["pair_loop"] = r.pair_loop;
    j["neighbour_rebuilds"] = r.neighbour_rebuilds;
    j["neighbour_pairs"] = r.neighbour_pairs;
    j["build"] = build_label();  // which build made it (build_info.hpp): a resume across builds is refused
    j["contacts"] = r.contacts;
    if (r.benchmark_wall_time > 0) {
        j["benchmark_wall_time_s"] = r.benchmark_wall_time;
        j["benchmark_particle_steps_per_s"] = r.benchmark_particle_steps_per_s;
    }
    if (r.energy) {  // the ledger's fields only when it was on, so a run without it writes what it always did
        const EnergyTerms& e = *r.energy;
        j["energy_balance_error"] = e.balance_error;
        j["energy_balance_residual_J"] = e.residual;
        j["energy_largest_creation"] = e.largest_creation;
        j["energy_gravity_work_J"] = e.gravity_work;
        j["energy_wall_work_J"] = e.wall_work;
        j["energy_inserted_kinetic_J"] = e.inserted_kinetic;
        j["energy_kinetic_start_J"] = e.kinetic_start;
        j["energy_kinetic_end_J"] = e.kinetic_end;
        j["energy_stored_normal_J"] = e.stored_normal;
        j["energy_stored_cohesion_J"] = e.stored_cohesion;
        j["energy_stored_tangential_J"] = e.stored_tangential;
        j["energy_stored_rolling_J"] = e.stored_rolling;
        j["energy_normal_damping_J"] = e.damping;
        j["energy_normal_hysteresis_J"] = e.hysteresis;
        j["energy_friction_J"] = e.friction;
        j["energy_rolling_J"] = e.rolling;
        j["energy_cohesion_J"] = e.cohesion;
        j["energy_removed_kinetic_J"] = e.removed_kinetic;
        j["energy_removed_stored_J"] = e.removed_stored;
    }
    return j;
}

void write_file_atomically(const std::string& path, const std::string& content) {
    const std::string tmp = path + ".tmp";
    std::error_code ec;
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) throw std::runtime_error("cannot write " + path + ": cannot open " + tmp);
        out << content;
        out.flush();
        if (!out) {
            out.close();
            std::filesystem::remove(tmp, ec);
            throw std::runtime_error("cannot write " + path + ": write to " + tmp + " failed");
        }
    }
    std::filesystem::rename(tmp, path, ec);
    if (ec) {
        std::filesystem::remove(tmp, ec);
        throw std::runtime_error("cannot write " + path + ": rename from " + tmp + " failed");
    }
}

namespace {

struct H5 {  // closes an HDF5 handle on scope exit
    hid_t id;
    herr_t (*close)(hid_t);
    ~H5() {
        if (id >= 0) close(id);
    }
};

void check(hid_t id, const std::string& what) {
    if (id < 0) throw std::runtime_error("HDF5: cannot " + what);
}

/// Creation property lists without object timestamps, so that the same run writes the same bytes (a file
/// compared after a resume differs only in its timing fields).
hid_t untimed(hid_t kind) {
    static const hid_t dataset = [] {
        const hid_t p = H5Pcreate(H5P_DATASET_CREATE);
        H5Pset_obj_track_times(p, false);
        return p;
    }();
    static const hid_t group = [] {
        const hid_t p = H5Pcreate(H5P_GROUP_CREATE);
        H5Pset_obj_track_times(p, false);
        return p;
    }();
    return kind == H5P_DATASET_CREATE ? dataset : group;
}

void write_matrix(hid_t group, const char* name, const std::vector<double>& data, hsize_t rows, hsize_t cols) {
    const hsize_t dims[2] = {rows, cols};
    H5 space{H5Screate_simple(cols == 1 ? 1 : 2, dims, nullptr), H5Sclose};
    check(space.id, "create a dataspace");
    H5 set{H5Dcreate2(group, name, H5T_NATIVE_DOUBLE, space.id, H5P_DEFAULT, untimed(H5P_DATASET_CREATE), H5P_DEFAULT), H5Dclose};
    check(set.id, std::string("create dataset ") + name);
    if (rows * cols > 0 && H5Dwrite(set.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()) < 0)
        throw std::runtime_error(std::string("HDF5: cannot write ") + name);
}

void write_vectors(hid_t group, const char* name, const std::vector<Vec3>& v) {
    std::vector<double> flat;
    flat.reserve(3 * v.size());
    for (const Vec3& x : v) flat.insert(flat.end(), {x.x(), x.y(), x.z()});
    write_matrix(group, name, flat, v.size(), 3);
}

void attr_string(hid_t obj, const char* name, const std::string& value) {
    H5 type{H5Tcopy(H5T_C_S1), H5Tclose};
    H5Tset_size(type.id, value.size() + 1);
    H5 space{H5Screate(H5S_SCALAR), H5Sclose};
    H5 a{H5Acreate2(obj, name, type.id, space.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
    check(a.id, std::string("create attribute ") + name);
    H5Awrite(a.id, type.id, value.c_str());
}

void attr_double(hid_t obj, const char* name, double value) {
    H5 space{H5Screate(H5S_SCALAR), H5Sclose};
    H5 a{H5Acreate2(obj, name, H5T_NATIVE_DOUBLE, space.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
    check(a.id, std::string("create attribute ") + name);
    H5Awrite(a.id, H5T_NATIVE_DOUBLE, &value);
}

std::string xdmf(const std::string& h5_name, std::size_t n) {
    std::ostringstream x;
    x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n  <Grid Name=\"particles\" GridType=\"Uniform\">\n"
      << "   <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\"/>\n"
      << "   <Geometry GeometryType=\"XYZ\">\n    <DataItem Dimensions=\"" << n
      << " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << h5_name << ":/particles/position</DataItem>\n"
      << "   </Geometry>\n";
    for (const char* name : {"velocity", "angular_velocity"})
        x << "   <Attribute Name=\"" << name << "\" AttributeType=\"Vector\" Center=\"Node\">\n    <DataItem Dimensions=\"" << n
          << " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << h5_name << ":/particles/" << name
          << "</DataItem>\n   </Attribute>\n";
    x << "   <Attribute Name=\"radius\" AttributeType=\"Scalar\" Center=\"Node\">\n    <DataItem Dimensions=\"" << n
      << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << h5_name << ":/particles/radius</DataItem>\n"
      << "   </Attribute>\n  </Grid>\n </Domain>\n</Xdmf>\n";
    return x.str();
}

}  // namespace

void write_repose_hdf5(const std::string& path, const ReposeConfig& cfg, const ReposeResult& r) {
    const std::filesystem::path out(path);
    const std::string tmp = path + ".tmp";
    {
        H5 file{H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose};
        check(file.id, "create '" + tmp + "'");
        attr_string(file.id, "parameters_json", to_json(cfg).dump(1));
        attr_string(file.id, "results_json", result_json(r).dump(1));
        attr_string(file.id, "combination", to_string(cfg.model));
        attr_string(file.id, "soildem_version", "0.1.0");
        H5 results{H5Gcreate2(file.id, "results", H5P_DEFAULT, untimed(H5P_GROUP_CREATE), H5P_DEFAULT), H5Gclose};
        const nlohmann::json figures = result_json(r);
        for (const auto& [key, value] : figures.items())
            if (value.is_number()) attr_double(results.id, key.c_str(), value.get<double>());
            else if (value.is_boolean()) attr_double(results.id, key.c_str(), value.get<bool>() ? 1 : 0);
            else if (value.is_string()) attr_string(results.id, key.c_str(), value.get<std::string>());
        H5 parts{H5Gcreate2(file.id, "particles", H5P_DEFAULT, untimed(H5P_GROUP_CREATE), H5P_DEFAULT), H5Gclose};
        write_vectors(parts.id, "position", r.position);
        write_vectors(parts.id, "velocity", r.velocity);
        write_vectors(parts.id, "angular_velocity", r.angular_velocity);
        write_matrix(parts.id, "radius", r.radius, r.radius.size(), 1);
        H5 prof{H5Gcreate2(file.id, "profile", H5P_DEFAULT, untimed(H5P_GROUP_CREATE), H5P_DEFAULT), H5Gclose};
        write_matrix(prof.id, "r", r.heap.profile_r, r.heap.profile_r.size(), 1);
        write_matrix(prof.id, "z_top", r.heap.profile_z, r.heap.profile_z.size(), 1);
        attr_double(prof.id, "fit_intercept_m", r.heap.fit_intercept);
        attr_double(prof.id, "fit_slope", r.heap.fit_slope);
        attr_double(prof.id, "fit_r_min_m", r.heap.fit_r_min);
        attr_double(prof.id, "fit_r_max_m", r.heap.fit_r_max);
        write_matrix(prof.id, "z_mean", r.heap.profile_mean, r.heap.profile_mean.size(), 1);
        write_matrix(prof.id, "z_sd", r.heap.profile_sd, r.heap.profile_sd.size(), 1);
        H5 fill{H5Gcreate2(file.id, "fill", H5P_DEFAULT, untimed(H5P_GROUP_CREATE), H5P_DEFAULT), H5Gclose};
        write_vectors(fill.id, "position", r.fill_position);  // the settled, trimmed fill before the lift
        write_matrix(fill.id, "radius", r.fill_radius, r.fill_radius.size(), 1);
        H5 settle{H5Gcreate2(file.id, "settle", H5P_DEFAULT, untimed(H5P_GROUP_CREATE), H5P_DEFAULT), H5Gclose};
        write_matrix(settle.id, "time", r.settle_time, r.settle_time.size(), 1);        // [s] from the final settle's start
        write_matrix(settle.id, "heap_height", r.settle_height, r.settle_height.size(), 1);  // H [m]
    }
    std::filesystem::rename(tmp, path);
    std::filesystem::path x = out;
    x.replace_extension(".xdmf");
    write_file_atomically(x.string(), xdmf(out.filename().string(), r.position.size()));
}

ParticleSnapshot read_particles_hdf5(const std::string& path, const std::string& group) {
    H5 file{H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
    check(file.id, "open '" + path + "'");
    auto read = [&](const char* name, std::size_t cols) {
        H5 set{H5Dopen2(file.id, name, H5P_DEFAULT), H5Dclose};
        check(set.id, std::string("open ") + name + " in '" + path + "'");
        H5 space{H5Dget_space(set.id), H5Sclose};
        hsize_t dims[2] = {0, 1};
        H5Sget_simple_extent_dims(space.id, dims, nullptr);
        std::vector<double> v(dims[0] * cols);
        if (!v.empty() && H5Dread(set.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
            throw std::runtime_error(std::string("HDF5: cannot read ") + name + " in '" + path + "'");
        return v;
    };
    const std::vector<double> x = read(("/" + group + "/position").c_str(), 3);
    ParticleSnapshot snap;
    snap.radius = read(("/" + group + "/radius").c_str(), 1);
    for (std::size_t i = 0; i + 2 < x.size(); i += 3) snap.position.emplace_back(x[i], x[i + 1], x[i + 2]);
    if (snap.position.size() != snap.radius.size()) throw std::runtime_error("'" + path + "': positions and radii differ in number");
    return snap;
}

bool draw_with_gnuplot(const std::string& png, const std::string& script, const std::vector<std::string>& scratch) {
    const std::string gp = png + ".gp.tmp";
    {
        std::ofstream s(gp);
        s << script;
    }
    const bool drawn = std::system(("gnuplot '" + gp + "' 2>/dev/null").c_str()) == 0 && std::filesystem::exists(png + ".tmp");
    if (drawn) std::filesystem::rename(png + ".tmp", png);
    else std::filesystem::remove(png + ".tmp");
    std::filesystem::remove(gp);
    for (const auto& f : scratch) std::filesystem::remove(f);
    return drawn;
}

bool write_heap_png(const std::string& path, const ReposeConfig& cfg, const ReposeResult& r, const std::string& title) {
    const std::string stem = path + ".tmp";
    {
        std::ofstream d(stem + ".dat");
        for (std::size_t i = 0; i < r.position.size(); ++i)
            d << r.position[i].x() * 1e3 << ' ' << r.position[i].z() * 1e3 << ' ' << r.radius[i] * 1e3 << '\n';
    }
    const double R = 0.5 * cfg.geometry.base_diameter * 1e3;
    const auto& h = r.heap;
    std::ostringstream gp;
    gp << "set terminal pngcairo size 900,420 font 'sans,11'\nset output '" << path << ".tmp'\n"
       << "set size ratio -1\nset xrange [" << -R - 5 << ":" << R + 5 << "]\nset yrange [-2:"
       << std::max(70.0, h.height * 1e3 + 10) << "]\n"
       << "set xlabel 'x [mm]'\nset ylabel 'z [mm]'\nset key top right\n"
       << "set title \"" << title << "\\nheight method " << std::fixed;
    gp.precision(1);
    gp << h.angle_height_deg << " deg (H = " << h.height * 1e3 << " mm)   flank fit ";
    if (std::isfinite(h.angle_fit_deg)) gp << h.angle_fit_deg << " +- " << h.angle_fit_stderr_deg << " deg";
    else gp << "n/a";
    gp << "\"\nset object 1 rect from " << -R << ",-1 to " << R << ",0 fc rgb '#777777' fs solid noborder\n";
    gp.precision(6);
    gp << "a = " << h.fit_intercept * 1e3 << "; b = " << h.fit_slope << "; r0 = " << h.fit_r_min * 1e3
       << "; r1 = " << h.fit_r_max * 1e3 << "\n"
       << "fit_line(x) = (abs(x) >= r0 - 3 && abs(x) <= r1 + 3) ? a + b*abs(x) : 1/0\n"
       << "set samples 800\n"
       << "plot '" << stem << ".dat' using 1:2:3 with circles fc rgb '#a0522d' fs transparent solid 0.5 noborder title 'particles',"
       << (std::isfinite(h.angle_fit_deg) ? " fit_line(x) with lines lw 2 lc rgb '#1f4e9a' title 'flank fit'," : "")
       << " 2*" << h.height * 1e3 << "/" << 2 * R << "*(" << R << "-abs(x)) with lines dt 2 lc rgb '#333333' title 'atan(2H/D)'\n";
    return draw_with_gnuplot(path, gp.str(), {stem + ".dat"});
}

}  // namespace soildem
