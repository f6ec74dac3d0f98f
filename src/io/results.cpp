// io/results.cpp -- snapshots and the result files (layout in results.hpp and paper/output-format.md).
#include "io/results.hpp"

#include "engine/step.hpp"

#include "core/check.hpp"
#include "core/provenance.hpp"
#include "io/csv.hpp"
#include "io/history.hpp"
#include "io/hdf5_file.hpp"
#include "io/output_files.hpp"
#include "io/xdmf.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <limits>
#include <numbers>
#include <set>
#include <stdexcept>
#include <system_error>
#include <unistd.h>

namespace adem {

Snapshot snapshot_of(const World& w)
{
    Snapshot s;
    s.step = w.step;
    s.time = w.time;
    const std::size_t n = w.balls.size();
    const bool loaded = w.force.size() == n;   // empty before prepare(): no loads yet
    for (std::size_t i = 0; i < n; ++i) {
        const Ball& b = w.balls[i];
        s.position.push_back(b.position);
        const auto id = static_cast<BallId>(i);   // v^n, at the time of the positions (theory.md §7.1)
        s.velocity.push_back(loaded && w.net_force.size() == n ? synchronous_velocity(w, id) : b.velocity);
        s.spin.push_back(loaded && w.net_moment.size() == n ? synchronous_spin(w, id) : b.spin);
        s.orientation.push_back(b.orientation);
        s.radius.push_back(b.radius);
        s.fixed.push_back(b.fixed ? 1 : 0);
        s.force.push_back(loaded ? w.force[i] : Vec3::Zero());
    }
    for_each_bond_set(w, [&](const auto& set) {   // every bond law, one set after the other
        using Law = typename LawOf<typename std::decay_t<decltype(set)>::value_type>::type;
        for (const auto& bond : set) {
            const BondLoads l = Law::loads(bond.state);
            s.bond_pair.emplace_back(bond.a, bond.b);
            s.bond_force_n.push_back(l.force_n);
            s.bond_force_s.push_back(l.force_s);
            s.bond_moment_n.push_back(l.moment_n);
            s.bond_moment_s.push_back(l.moment_s);
            s.bond_sigma_max.push_back(Law::sigma_max(bond.params, bond.state));
            s.bond_tau_max.push_back(Law::tau_max(bond.params, bond.state));
        }
    });
    for_each_contact_set(w, [&](const auto& set) {   // the force network: contacts that touch
        using Law = typename LawOf<typename std::decay_t<decltype(set)>::value_type>::type;
        for (const auto& c : set) {
            const Ball& a = w.balls[c.a];
            const Ball& b = w.balls[c.b];
            const double overlap = a.radius + b.radius - (b.position - a.position).norm();   // theory.md §0.2
            if (!(overlap > 0.0)) continue;
            const ContactForce f = Law::force(c.params, c.state, overlap);
            s.contact_pair.emplace_back(c.a, c.b);
            s.contact_force_n.push_back(f.normal);
            s.contact_force_s.push_back(f.shear);
        }
    });
    for (std::size_t k = 0; k < w.walls.size(); ++k) {
        const Wall& x = w.walls[k];
        s.wall_name.push_back(x.name);
        s.wall_kind.push_back(x.kind == Wall::Kind::plane ? 0 : 1);
        s.wall_point.push_back(x.point);
        s.wall_direction.push_back(x.direction);
        s.wall_radius.push_back(x.kind == Wall::Kind::plane ? 0.0 : x.radius);
        s.wall_velocity.push_back(x.velocity);
        s.wall_force.push_back(x.force);
        add_wall_surface(s, static_cast<int>(k), x, s.position, s.radius);
    }
    s.broken = w.breakages;
    return s;
}

void add_wall_surface(Snapshot& s, int wall, const Wall& w, const std::vector<Vec3>& centres,
                      const std::vector<double>& radii, int segments)
{
    if (centres.empty()) return;
    const Vec3 e = w.direction.normalized();
    const Vec3 e1 = e.unitOrthogonal();
    const Vec3 e2 = e.cross(e1);   // e1 x e2 = e
    const auto base = static_cast<int>(s.wall_vertex.size());
    const auto extent = [&](const Vec3& axis, double& lo, double& hi) {   // of the balls, along axis
        lo = std::numeric_limits<double>::infinity();
        hi = -lo;
        for (std::size_t i = 0; i < centres.size(); ++i) {
            const double t = (centres[i] - w.point).dot(axis);
            lo = std::min(lo, t - radii[i]);
            hi = std::max(hi, t + radii[i]);
        }
        const double margin = 0.05 * (hi - lo);
        lo -= margin;
        hi += margin;
    };
    if (w.kind == Wall::Kind::plane) {   // corners counter-clockwise about e, which points to the balls
        double a0, a1, b0, b1;
        extent(e1, a0, a1);
        extent(e2, b0, b1);
        for (const auto& [a, b] : {std::pair{a0, b0}, {a1, b0}, {a1, b1}, {a0, b1}})
            s.wall_vertex.push_back(w.point + a * e1 + b * e2);
        s.wall_quad.push_back({base, base + 1, base + 2, base + 3});
        s.quad_wall.push_back(wall);
        return;
    }
    double z0, z1;   // the tube: vertex 2j at (theta_j, z0), 2j+1 at (theta_j, z1)
    extent(e, z0, z1);
    for (int j = 0; j < segments; ++j) {
        const double theta = 2.0 * std::numbers::pi * j / segments;
        const Vec3 radial = w.radius * (std::cos(theta) * e1 + std::sin(theta) * e2);
        s.wall_vertex.push_back(w.point + radial + z0 * e);
        s.wall_vertex.push_back(w.point + radial + z1 * e);
    }
    for (int j = 0; j < segments; ++j) {   // counter-clockwise seen from the axis (inside)
        const int here = base + 2 * j, next = base + 2 * ((j + 1) % segments);
        s.wall_quad.push_back({here, here + 1, next + 1, next});
        s.quad_wall.push_back(wall);
    }
}

namespace {

namespace fs = std::filesystem;

fs::path with_suffix(const fs::path& p, const char* suffix)
{
    fs::path out = p;
    out += suffix;
    return out;
}


std::vector<double> flat(const std::vector<Vec3>& v)
{
    std::vector<double> out;
    out.reserve(3 * v.size());
    for (const Vec3& x : v) out.insert(out.end(), {x.x(), x.y(), x.z()});
    return out;
}

std::vector<double> flat(const std::vector<Quat>& v)
{
    std::vector<double> out;
    out.reserve(4 * v.size());
    for (const Quat& q : v) out.insert(out.end(), {q.w(), q.x(), q.y(), q.z()});
    return out;
}

// Every dataset carries its unit ("units") and what it holds, in words ("meaning"): the
// same text as paper/output-format.md.
template <class T>
void put(hid_t group, const std::string& name, const std::vector<T>& v, const std::string& units,
         const std::string& meaning)
{
    h5::write_dataset<T>(group, name, v, {v.size()}, units);
    h5::write_meaning(group, name, meaning);
}

// Ball pairs as an M x 2 dataset "pair" (the XDMF line connectivity).
void put_pairs(hid_t group, const std::vector<std::pair<BallId, BallId>>& pairs, const std::string& meaning)
{
    std::vector<std::int32_t> flat_pairs;
    flat_pairs.reserve(2 * pairs.size());
    for (const auto& [a, b] : pairs) flat_pairs.insert(flat_pairs.end(), {a, b});
    h5::write_dataset<std::int32_t>(group, "pair", flat_pairs, {pairs.size(), 2}, "-");
    h5::write_meaning(group, "pair", meaning);
}

void put3(hid_t group, const std::string& name, const std::vector<Vec3>& v, const std::string& units,
          const std::string& meaning)
{
    h5::write_dataset<double>(group, name, flat(v), {v.size(), 3}, units);
    h5::write_meaning(group, name, meaning);
}

// The breakage log into `g`, one dataset per field; with_id adds the row numbers (the
// XDMF vertex connectivity of a snapshot's broken bonds).
void write_breakages(hid_t g, const std::vector<Breakage>& breakages, bool with_id)
{
    const std::size_t k = breakages.size();
    std::vector<std::int64_t> step;
    std::vector<double> time, sigma, tau;
    std::vector<std::int32_t> a, b, id;
    std::vector<std::uint8_t> mode;
    std::vector<Vec3> point;
    for (const Breakage& e : breakages) {
        step.push_back(e.step);
        time.push_back(e.time);
        a.push_back(e.a);
        b.push_back(e.b);
        point.push_back(e.point);
        mode.push_back(static_cast<std::uint8_t>(e.mode));
        sigma.push_back(e.sigma_max);
        tau.push_back(e.tau_max);
        id.push_back(static_cast<std::int32_t>(id.size()));
    }
    put(g, "step", step, "-", "step n in which the bond broke");
    put(g, "time", time, "s", "time t^n of the breakage");
    put(g, "a", a, "-", "ball id a of the bond (a < b)");
    put(g, "b", b, "-", "ball id b of the bond");
    h5::write_dataset<double>(g, "point", flat(point), {k, 3}, "m");
    h5::write_meaning(g, "point", "contact point of the bond at breakage, global frame");
    put(g, "mode", mode, "-", "0 none, 1 tension, 2 shear, 3 both");
    put(g, "sigma_max", sigma, "Pa", "largest tensile rim stress at breakage, tension positive");
    put(g, "tau_max", tau, "Pa", "largest shear rim stress at breakage");
    if (with_id) put(g, "id", id, "-", "row 0..K-1 (the XDMF vertex connectivity of the broken bonds)");
}

void check_snapshot(const Snapshot& s)
{
    const std::size_t n = s.position.size();
    require(s.velocity.size() == n && s.spin.size() == n && s.force.size() == n
                && s.orientation.size() == n && s.radius.size() == n && s.fixed.size() == n,
            "snapshot of step " + std::to_string(s.step) + ": ball arrays differ in length");
    const std::size_t m = s.bond_pair.size();
    require(s.bond_force_n.size() == m && s.bond_force_s.size() == m && s.bond_moment_n.size() == m
                && s.bond_moment_s.size() == m && s.bond_sigma_max.size() == m
                && s.bond_tau_max.size() == m,
            "snapshot of step " + std::to_string(s.step) + ": bond arrays differ in length");
    const std::string of = "snapshot of step " + std::to_string(s.step) + ": ";
    const auto check_pairs = [&](const std::vector<std::pair<BallId, BallId>>& pairs, const char* what) {
        for (const auto& [a, b] : pairs)
            require(a >= 0 && b >= 0 && static_cast<std::size_t>(a) < n && static_cast<std::size_t>(b) < n,
                    of + what + " (" + std::to_string(a) + ", " + std::to_string(b) + ") names a ball outside 0.."
                        + std::to_string(n));
    };
    check_pairs(s.bond_pair, "bond");
    const std::size_t c = s.contact_pair.size();
    require(s.contact_force_n.size() == c && s.contact_force_s.size() == c, of + "contact arrays differ in length");
    check_pairs(s.contact_pair, "contact");
    const std::size_t w = s.wall_name.size();
    require(s.wall_kind.size() == w && s.wall_point.size() == w && s.wall_direction.size() == w
                && s.wall_radius.size() == w && s.wall_velocity.size() == w && s.wall_force.size() == w,
            of + "wall arrays differ in length");
    require(s.quad_wall.size() == s.wall_quad.size(), of + "wall quads and their walls differ in length");
    for (std::size_t q = 0; q < s.wall_quad.size(); ++q) {
        require(s.quad_wall[q] >= 0 && static_cast<std::size_t>(s.quad_wall[q]) < w,
                of + "wall quad " + std::to_string(q) + " names a wall outside 0.." + std::to_string(w));
        for (int v : s.wall_quad[q])
            require(v >= 0 && static_cast<std::size_t>(v) < s.wall_vertex.size(),
                    of + "wall quad " + std::to_string(q) + " names a vertex outside 0.."
                        + std::to_string(s.wall_vertex.size()));
    }
}

// Names become HDF5 link names and CSV header fields.
void check_columns(const std::vector<HistoryColumn>& columns)
{
    std::set<std::string> seen;
    for (const HistoryColumn& c : columns) {
        require(!c.name.empty() && c.name != "." && c.name.find_first_of("/,\"\n\r") == std::string::npos,
                "history column \"" + c.name + "\": a name must be non-empty, without / , \" or newline");
        require(c.unit.find_first_of(",[]\"\n\r") == std::string::npos,
                "history column " + c.name + ": unit \"" + c.unit + "\" holds , [ ] \" or newline");
        require(seen.insert(c.name).second, "history column " + c.name + " appears twice");
    }
}

// A recorded number that is NaN or infinite is an instability, never a result.
void check_finite(double x, std::int64_t step, const std::string& item)
{
    if (std::isfinite(x)) return;
    throw InstabilityError("step " + std::to_string(step) + ": " + (std::isnan(x) ? "NaN" : "infinity") + " in "
                           + item + "; likely cause: a zero, tiny or non-finite size, stiffness or strength, or a "
                           "time step above the stable limit");
}

void check_finite(const Vec3& v, std::int64_t step, const std::string& item)
{
    for (int k = 0; k < 3; ++k) check_finite(v[k], step, item);
}

void check_snapshot_finite(const Snapshot& s)
{
    for (std::size_t i = 0; i < s.position.size(); ++i) {
        const std::string ball = " of ball " + std::to_string(i);
        check_finite(s.position[i], s.step, "the snapshot's position" + ball);
        check_finite(s.velocity[i], s.step, "the snapshot's velocity" + ball);
        check_finite(s.spin[i], s.step, "the snapshot's spin" + ball);
        check_finite(s.force[i], s.step, "the snapshot's force" + ball);
        check_finite(s.radius[i], s.step, "the snapshot's radius" + ball);
        for (double q : s.orientation[i].coeffs()) check_finite(q, s.step, "the snapshot's orientation" + ball);
    }
    for (std::size_t k = 0; k < s.bond_pair.size(); ++k) {
        const std::string bond = " of bond " + std::to_string(s.bond_pair[k].first) + "-"
                                 + std::to_string(s.bond_pair[k].second);
        check_finite(s.bond_force_n[k], s.step, "the snapshot's force_n" + bond);
        check_finite(s.bond_force_s[k], s.step, "the snapshot's force_s" + bond);
        check_finite(s.bond_moment_n[k], s.step, "the snapshot's moment_n" + bond);
        check_finite(s.bond_moment_s[k], s.step, "the snapshot's moment_s" + bond);
        check_finite(s.bond_sigma_max[k], s.step, "the snapshot's sigma_max" + bond);
        check_finite(s.bond_tau_max[k], s.step, "the snapshot's tau_max" + bond);
    }
    for (std::size_t k = 0; k < s.contact_pair.size(); ++k) {
        const std::string contact = " of contact " + std::to_string(s.contact_pair[k].first) + "-"
                                    + std::to_string(s.contact_pair[k].second);
        check_finite(s.contact_force_n[k], s.step, "the snapshot's force_n" + contact);
        check_finite(s.contact_force_s[k], s.step, "the snapshot's force_s" + contact);
    }
    for (std::size_t k = 0; k < s.wall_name.size(); ++k) {
        const std::string wall = " of wall " + s.wall_name[k];
        check_finite(s.wall_point[k], s.step, "the snapshot's point" + wall);
        check_finite(s.wall_velocity[k], s.step, "the snapshot's velocity" + wall);
        check_finite(s.wall_force[k], s.step, "the snapshot's force" + wall);
    }
    for (std::size_t k = 0; k < s.wall_vertex.size(); ++k)
        check_finite(s.wall_vertex[k], s.step, "the snapshot's wall vertex " + std::to_string(k));
    for (const Breakage& e : s.broken) {
        const std::string bond = " of broken bond " + std::to_string(e.a) + "-" + std::to_string(e.b);
        check_finite(e.point, s.step, "the snapshot's breakage point" + bond);
        check_finite(e.sigma_max, s.step, "the snapshot's breakage sigma_max" + bond);
        check_finite(e.tau_max, s.step, "the snapshot's breakage tau_max" + bond);
    }
}

// An identifier of one run, written into its files: the time, the process and a clock tick.
std::string new_run_id()
{
    const auto tick = std::chrono::steady_clock::now().time_since_epoch().count();
    Fnv1a64 h;
    h.add(&tick, sizeof tick);
    return utc_now() + "-" + std::to_string(::getpid()) + "-" + h.hex().substr(0, 8);
}

}  // namespace

struct ResultWriter::Impl {
    fs::path dir;
    std::string name;
    std::string run_id;
    h5::Id file;
    h5::Id snapshots;
    std::vector<XdmfSnapshot> written;
    std::set<std::int64_t> steps;
    std::vector<HistoryColumn> columns;
    bool history_begun = false;
    std::size_t step_column = 0;          // the column "step", if any (columns.size(): none)
    std::int64_t history_rows = 0;
    std::ofstream csv_out, rows_out;      // NAME.csv partial, the rows as binary64 (native order)
    Fnv1a64 csv_sum, rows_sum;
    fs::path kept_rows;                   // a checkpointed run's rows file (else a partial)
    std::int64_t resumed_rows = 0;        // rows of kept_rows taken over from a checkpoint
    std::vector<fs::path> partials;       // every partial file this writer made
    bool finished = false;

    fs::path final_path(const char* ext) const { return with_suffix(dir / name, ext); }
    fs::path h5() const { return final_path(".h5"); }
    fs::path csv() const { return final_path(".csv"); }
    fs::path xdmf() const { return final_path(".xdmf"); }
    fs::path rows_file() const { return kept_rows.empty() ? partial_path(final_path(".history")) : kept_rows; }

    void csv_row(const double* row)
    {
        std::vector<std::string> cells;
        cells.reserve(columns.size());
        for (std::size_t j = 0; j < columns.size(); ++j) cells.push_back(full_precision(row[j]));
        csv_line(cells);
    }

    fs::path open_partial(const fs::path& final_file)
    {
        const fs::path p = partial_path(final_file);
        run_files::writing(p, final_file);
        partials.push_back(p);
        return p;
    }

    ~Impl()
    {
        snapshots.reset();
        file.reset();
        csv_out.close();
        rows_out.close();
        std::error_code ec;   // best effort while unwinding
        for (const fs::path& p : partials) {
            fs::remove(p, ec);
            run_files::done(p);
        }
    }

    void flush()
    {
        h5::check_status(H5Fflush(file.get(), H5F_SCOPE_LOCAL), "H5Fflush", partial_path(h5()).string());
    }

    void csv_line(const std::vector<std::string>& cells)
    {
        std::string line;
        for (std::size_t j = 0; j < cells.size(); ++j) {
            if (j) line += ',';
            line += csv_field(cells[j]);
        }
        line += '\n';
        csv_sum.add(line.data(), line.size());
        csv_out << line;
        if (!csv_out) throw std::runtime_error("cannot write " + partial_path(csv()).string());
    }
};

ResultWriter::ResultWriter(const fs::path& dir, const std::string& name, const std::string& scene_text,
                           const std::map<std::string, std::string>& provenance)
    : impl_(std::make_unique<Impl>())
{
    output_file(dir, name, "output.stem");   // one path component inside dir, or InputError
    impl_->dir = dir;
    impl_->name = name;
    impl_->run_id = new_run_id();
    if (!dir.empty()) {
        std::error_code ec;
        fs::create_directories(dir, ec);
        if (ec) throw std::runtime_error("cannot create output directory " + dir.string() + ": " + ec.message());
    }
    const fs::path h5_partial = impl_->open_partial(h5_path());
    impl_->open_partial(xdmf_path());   // written at finish; named now, so an interruption reports NAME.xdmf
    impl_->file = h5::create_file(h5_partial);
    const hid_t root = impl_->file.get();
    h5::write_attribute(root, "scene", scene_text);

    std::map<std::string, std::string> prov = provenance;
    prov.try_emplace("program", "asphalt-dem");
    prov.try_emplace("version", program_version());
    prov.try_emplace("commit", build_commit());
    prov.try_emplace("build", build_description());
    prov.try_emplace("created", utc_now());
    prov["run_id"] = impl_->run_id;
    h5::Id group = h5::create_group(root, "provenance");
    for (const auto& [key, value] : prov) h5::write_attribute(group.get(), key, value);
    group.close("H5Gclose", "/provenance");

    impl_->snapshots = h5::create_group(root, "snapshots", /*track_order=*/true);
    impl_->flush();
}

ResultWriter::~ResultWriter() = default;

void ResultWriter::add_snapshot(const Snapshot& s)
{
    require(!impl_->finished, "add_snapshot after finish");
    check_snapshot(s);
    check_snapshot_finite(s);
    require(impl_->steps.insert(s.step).second,
            "a snapshot of step " + std::to_string(s.step) + " was already written");
    const std::size_t n = s.position.size();
    const std::size_t m = s.bond_pair.size();
    const std::string name = std::to_string(s.step);

    h5::Id snap = h5::create_group(impl_->snapshots.get(), name);
    h5::write_attribute(snap.get(), "step", s.step);
    h5::write_attribute(snap.get(), "time", s.time);

    h5::Id balls = h5::create_group(snap.get(), "balls");
    const hid_t b = balls.get();
    put3(b, "position", s.position, "m", "centre x^n of each ball, global frame");
    put3(b, "velocity", s.velocity, "m/s", "velocity v^n at the time of the positions (a pebble: its clump's rigid motion)");
    put3(b, "spin", s.spin, "rad/s", "angular velocity omega^n, global frame");
    h5::write_dataset<double>(b, "orientation", flat(s.orientation), {n, 4}, "-");
    h5::write_meaning(b, "orientation", "unit quaternion rotating the ball's body frame into the global frame, "
                                        "columns w x y z (scalar first)");
    put(b, "radius", s.radius, "m", "radius");
    put3(b, "force", s.force, "N", "sum of the contact and bond forces on the ball (no gravity, no applied load)");
    std::vector<std::int32_t> fixed(s.fixed.begin(), s.fixed.end()), id(n);
    for (std::size_t i = 0; i < n; ++i) id[i] = static_cast<std::int32_t>(i);
    put(b, "fixed", fixed, "-", "1: motion prescribed, 0: free");
    put(b, "id", id, "-", "ball id 0..N-1 (the ball's row; the XDMF vertex connectivity)");
    balls.close("H5Gclose", "/snapshots/" + name + "/balls");

    h5::Id bonds = h5::create_group(snap.get(), "bonds");
    const hid_t d = bonds.get();
    put_pairs(d, s.bond_pair, "ball ids (a, b) of each intact bond, a < b; its normal n points from a to b");
    put(d, "force_n", s.bond_force_n, "N", "normal force on ball a, compression positive (tension negative)");
    put3(d, "force_s", s.bond_force_s, "N", "shear force on ball a, in the bond plane");
    put(d, "moment_n", s.bond_moment_n, "N m", "twisting moment on ball a about n");
    put3(d, "moment_s", s.bond_moment_s, "N m", "bending moment on ball a, in the bond plane");
    put(d, "sigma_max", s.bond_sigma_max, "Pa", "largest tensile stress on the bond rim (seed Eq. 6), tension positive");
    put(d, "tau_max", s.bond_tau_max, "Pa", "largest shear stress on the bond rim (seed Eq. 7)");
    bonds.close("H5Gclose", "/snapshots/" + name + "/bonds");

    const std::size_t c = s.contact_pair.size();
    h5::Id contacts = h5::create_group(snap.get(), "contacts");
    const hid_t t = contacts.get();
    put_pairs(t, s.contact_pair, "ball ids (a, b) of each ball-ball contact that touches (overlap > 0), a < b; "
                                 "its normal n points from a to b");
    put(t, "force_n", s.contact_force_n, "N", "normal contact force on ball a, compression positive");
    put3(t, "force_s", s.contact_force_s, "N", "shear contact force on ball a, in the contact plane");
    contacts.close("H5Gclose", "/snapshots/" + name + "/contacts");

    const std::size_t q = s.wall_quad.size();
    h5::Id walls = h5::create_group(snap.get(), "walls");
    const hid_t g = walls.get();
    h5::write_strings(g, "name", s.wall_name, "-");
    h5::write_meaning(g, "name", "name of each wall, in wall order (wall index 0..W-1)");
    std::vector<std::int32_t> kind(s.wall_kind.begin(), s.wall_kind.end());
    put(g, "kind", kind, "-", "0: plane (platen), 1: inside of a cylinder (mould)");
    put3(g, "point", s.wall_point, "m", "plane: a point on it; cylinder: a point on its axis");
    put3(g, "direction", s.wall_direction, "-", "plane: unit normal towards the balls; cylinder: unit axis");
    put(g, "radius", s.wall_radius, "m", "cylinder: inner radius; plane: 0");
    put3(g, "velocity", s.wall_velocity, "m/s", "prescribed translation velocity of the wall");
    put3(g, "force", s.wall_force, "N", "force the balls exert on the wall (its reaction), last step");
    put3(g, "vertices", s.wall_vertex, "m", "vertices of the surface drawn for the walls (not part of the model: "
                                           "a plane is infinite, drawn over the balls' extent)");
    std::vector<std::int32_t> quads, quad_wall(s.quad_wall.begin(), s.quad_wall.end());
    std::vector<Vec3> quad_force, quad_velocity;
    quads.reserve(4 * q);
    for (std::size_t k = 0; k < q; ++k) {
        quads.insert(quads.end(), s.wall_quad[k].begin(), s.wall_quad[k].end());
        quad_force.push_back(s.wall_force[static_cast<std::size_t>(s.quad_wall[k])]);
        quad_velocity.push_back(s.wall_velocity[static_cast<std::size_t>(s.quad_wall[k])]);
    }
    h5::write_dataset<std::int32_t>(g, "quads", quads, {q, 4}, "-");
    h5::write_meaning(g, "quads", "vertex rows of each quadrilateral of the drawn surface, counter-clockwise seen "
                                  "from the balls (the XDMF connectivity)");
    put(g, "quad_wall", quad_wall, "-", "wall index of each quadrilateral");
    put3(g, "quad_force", quad_force, "N", "force on the quadrilateral's wall (the whole wall's, repeated per facet)");
    put3(g, "quad_velocity", quad_velocity, "m/s", "velocity of the quadrilateral's wall");
    walls.close("H5Gclose", "/snapshots/" + name + "/walls");
    h5::Id broken = h5::create_group(snap.get(), "broken");
    write_breakages(broken.get(), s.broken, true);
    broken.close("H5Gclose", "/snapshots/" + name + "/broken");

    snap.close("H5Gclose", "/snapshots/" + name);
    impl_->flush();
    impl_->written.push_back({s.step, s.time, n, m, c, s.wall_vertex.size(), q, s.broken.size()});
}

void ResultWriter::begin_history(const std::vector<HistoryColumn>& columns)
{
    require(!impl_->finished && !impl_->history_begun, "begin_history twice or after finish");
    check_columns(columns);
    Impl& m = *impl_;
    m.columns = columns;
    m.history_begun = true;
    m.step_column = columns.size();
    for (std::size_t j = 0; j < columns.size(); ++j)
        if (columns[j].name == "step") m.step_column = j;
    const fs::path csv_partial = m.open_partial(csv_path());
    m.csv_out.open(csv_partial, std::ios::binary | std::ios::trunc);
    if (!m.csv_out) throw std::runtime_error("cannot open " + csv_partial.string() + " for writing");
    std::vector<std::string> header;
    for (const HistoryColumn& c : columns) header.push_back(c.name + " [" + c.unit + "]");
    m.csv_line(header);
    const fs::path rows = m.kept_rows.empty() ? m.open_partial(m.final_path(".history")) : m.kept_rows;
    const std::size_t row_bytes = columns.size() * sizeof(double);
    if (m.resumed_rows > 0) {   // the rows before the checkpoint: kept, and the CSV rewritten from them
        fs::resize_file(rows, static_cast<std::uintmax_t>(m.resumed_rows) * row_bytes);
        std::ifstream in(rows, std::ios::binary);
        std::vector<double> row(columns.size());
        for (std::int64_t i = 0; i < m.resumed_rows; ++i) {
            in.read(reinterpret_cast<char*>(row.data()), static_cast<std::streamsize>(row_bytes));
            if (!in) throw std::runtime_error("cannot read back " + rows.string());
            m.csv_row(row.data());
            m.rows_sum.add(row.data(), row_bytes);
        }
        m.history_rows = m.resumed_rows;
        m.rows_out.open(rows, std::ios::binary | std::ios::app);
    } else {
        m.rows_out.open(rows, std::ios::binary | std::ios::trunc);
    }
    if (!m.rows_out) throw std::runtime_error("cannot open " + rows.string() + " for writing");
}

void ResultWriter::keep_history_in(const fs::path& rows_file)
{
    require(!impl_->history_begun, "keep_history_in after begin_history");
    impl_->kept_rows = rows_file;
}

void ResultWriter::save_checkpoint(const World& w, const fs::path& path, CheckpointInfo info)
{
    Impl& m = *impl_;
    require(m.history_begun && !m.kept_rows.empty() && info.progress, "save_checkpoint without kept history");
    m.rows_out.flush();
    if (!m.rows_out) throw std::runtime_error("cannot write " + m.rows_file().string());
    m.flush();
    CheckpointInfo::RunProgress& p = *info.progress;
    p.history_file = fs::proximate(m.kept_rows, path.parent_path().empty() ? fs::path(".") : path.parent_path()).string();
    p.history_rows = m.history_rows;
    p.history_checksum = m.rows_sum.hex();
    adem::save_checkpoint(w, path, info, [&](std::int64_t run) {
        h5::Id copies = h5::create_group(run, "snapshots", /*track_order=*/true);
        for (const XdmfSnapshot& x : m.written) {
            const std::string name = std::to_string(x.step);
            h5::check_status(H5Ocopy(m.snapshots.get(), name.c_str(), copies.get(), name.c_str(), H5P_DEFAULT,
                                     H5P_DEFAULT),
                             "H5Ocopy", "/snapshots/" + name);
        }
        copies.close("H5Gclose", "/run/snapshots");
    });
}

void ResultWriter::resume(const fs::path& checkpoint, const CheckpointInfo::RunProgress& p)
{
    Impl& m = *impl_;
    require(!m.history_begun && !m.kept_rows.empty(), "resume needs keep_history_in and comes before begin_history");
    {   // the snapshots written before the checkpoint, in their order
        h5::Id src = h5::open_file_read_only(checkpoint);
        h5::Id from = h5::open_group(src.get(), "run/snapshots");
        H5G_info_t info;
        h5::check_status(H5Gget_info(from.get(), &info), "H5Gget_info", checkpoint.string() + ":/run/snapshots");
        for (hsize_t i = 0; i < info.nlinks; ++i) {
            char name[32];
            if (H5Lget_name_by_idx(from.get(), ".", H5_INDEX_CRT_ORDER, H5_ITER_INC, i, name, sizeof name,
                                   H5P_DEFAULT) < 0)
                h5::fail("H5Lget_name_by_idx", checkpoint.string() + ":/run/snapshots");
            h5::check_status(H5Ocopy(from.get(), name, m.snapshots.get(), name, H5P_DEFAULT, H5P_DEFAULT), "H5Ocopy",
                             checkpoint.string() + ":/run/snapshots/" + name);
            h5::Id snap = h5::open_group(from.get(), name);
            XdmfSnapshot x;
            x.step = h5::read_int_attribute(snap.get(), "step");
            x.time = h5::read_double_attribute(snap.get(), "time");
            x.balls = static_cast<std::size_t>(h5::dataset_info(snap.get(), "balls/radius").dims.at(0));
            x.bonds = static_cast<std::size_t>(h5::dataset_info(snap.get(), "bonds/force_n").dims.at(0));
            const auto rows = [&](const char* set) {   // a snapshot of an older build may lack the group
                return h5::exists(snap.get(), set) ? static_cast<std::size_t>(h5::dataset_info(snap.get(), set).dims.at(0))
                                                   : std::size_t{0};
            };
            x.contacts = rows("contacts/force_n");
            x.wall_vertices = rows("walls/vertices");
            x.wall_quads = rows("walls/quads");
            x.breakages = rows("broken/mode");
            m.steps.insert(x.step);
            m.written.push_back(x);
        }
    }
    m.flush();
    const std::uintmax_t bytes = static_cast<std::uintmax_t>(p.history_rows) * p.history_columns.size() * sizeof(double);
    std::error_code ec;
    const std::uintmax_t size = fs::file_size(m.kept_rows, ec);
    Fnv1a64 sum;
    if (!ec && size >= bytes) {
        std::ifstream in(m.kept_rows, std::ios::binary);
        std::vector<char> buf(1 << 16);
        for (std::uintmax_t left = bytes; left > 0 && in;) {
            const auto n = static_cast<std::streamsize>(std::min<std::uintmax_t>(left, buf.size()));
            in.read(buf.data(), n);
            sum.add(buf.data(), static_cast<std::size_t>(in.gcount()));
            left -= static_cast<std::uintmax_t>(in.gcount());
            if (in.gcount() == 0) break;
        }
    }
    if (ec || size < bytes || sum.hex() != p.history_checksum)
        throw InputError(m.kept_rows.string(), {{"(history of " + checkpoint.string() + ")",
                                                 ec ? "missing" : std::to_string(size) + " bytes",
                                                 "its first " + std::to_string(p.history_rows) + " rows as saved with "
                                                 "the checkpoint (fnv1a64 " + p.history_checksum + "): it was "
                                                 "changed or started over by a later run"}});
    m.resumed_rows = p.history_rows;
}

void ResultWriter::add_history_row(const std::vector<double>& row)
{
    Impl& m = *impl_;
    require(m.history_begun && !m.finished, "add_history_row before begin_history or after finish");
    if (row.size() != m.columns.size())   // the message is built only when it is needed: this runs every step
        require(false, "history row " + std::to_string(m.history_rows) + " has " + std::to_string(row.size())
                           + " values for " + std::to_string(m.columns.size()) + " columns");
    for (std::size_t j = 0; j < row.size(); ++j) {
        if (std::isfinite(row[j])) continue;
        const std::int64_t step = m.step_column < row.size() && std::isfinite(row[m.step_column])
                                      ? static_cast<std::int64_t>(row[m.step_column])
                                      : m.history_rows;
        check_finite(row[j], step, "history column " + m.columns[j].name
                                       + (m.step_column < row.size() ? "" : " (row " + std::to_string(m.history_rows) + ")"));
    }
    m.csv_row(row.data());
    m.rows_sum.add(row.data(), row.size() * sizeof(double));
    m.rows_out.write(reinterpret_cast<const char*>(row.data()), static_cast<std::streamsize>(row.size() * sizeof(double)));
    if (!m.rows_out) throw std::runtime_error("cannot write " + m.rows_file().string());
    ++m.history_rows;
}

void ResultWriter::finish(const History& history, const std::vector<Breakage>& breakages)
{
    begin_history(history.columns);
    for (const auto& row : history.rows) add_history_row(row);
    finish(breakages);
}

void ResultWriter::finish(const std::vector<Breakage>& breakages)
{
    Impl& m = *impl_;
    require(!m.finished, "finish called twice");
    if (!m.history_begun) begin_history({});
    const hid_t root = m.file.get();

    m.rows_out.close();
    if (!m.rows_out) throw std::runtime_error("cannot write " + m.rows_file().string());
    m.csv_out.close();
    if (!m.csv_out) throw std::runtime_error("cannot write " + partial_path(csv_path()).string());
    {   // the history, read back from the rows file a block at a time
        h5::Id hist = h5::create_group(root, "history", /*track_order=*/true);
        const std::size_t c = m.columns.size();
        const auto rows = static_cast<hsize_t>(m.history_rows);
        std::vector<h5::Id> sets;
        for (const HistoryColumn& col : m.columns) {
            sets.push_back(h5::create_column(hist.get(), col.name, H5T_IEEE_F64LE, rows, col.unit));
            if (!col.meaning.empty()) h5::write_meaning(hist.get(), col.name, col.meaning);
        }
        std::ifstream in(m.rows_file(), std::ios::binary);
        constexpr hsize_t block = 4096;
        std::vector<double> buf, column;
        for (hsize_t first = 0; first < rows && c > 0; first += block) {
            const hsize_t n = std::min(block, rows - first);
            buf.resize(n * c);
            in.read(reinterpret_cast<char*>(buf.data()), static_cast<std::streamsize>(buf.size() * sizeof(double)));
            if (!in) throw std::runtime_error("cannot read back " + m.rows_file().string());
            column.resize(n);
            for (std::size_t j = 0; j < c; ++j) {
                for (hsize_t i = 0; i < n; ++i) column[i] = buf[i * c + j];
                h5::write_rows(sets[j].get(), H5T_NATIVE_DOUBLE, first, n, column.data());
            }
        }
        for (std::size_t j = 0; j < c; ++j) sets[j].close("H5Dclose", "/history/" + m.columns[j].name);
        hist.close("H5Gclose", "/history");
    }
    h5::Id brk = h5::create_group(root, "breakages");
    write_breakages(brk.get(), breakages, false);
    brk.close("H5Gclose", "/breakages");

    {
        h5::Id prov(h5::check_id(H5Gopen2(root, "provenance", H5P_DEFAULT), "H5Gopen2", "/provenance"), H5Gclose);
        h5::write_attribute(prov.get(), "csv_checksum", "fnv1a64:" + m.csv_sum.hex());
        prov.close("H5Gclose", "/provenance");
    }
    m.snapshots.close("H5Gclose", "/snapshots");
    h5::close_file(m.file, partial_path(h5_path()));
    write_xdmf(partial_path(xdmf_path()), h5_path().filename().string(), m.written);

    // NAME.h5 last: the set is complete once NAME.h5 is there, and it names its CSV by checksum.
    for (const fs::path& p : {csv_path(), xdmf_path(), h5_path()}) fs::rename(partial_path(p), p);
    m.finished = true;
    if (m.kept_rows.empty()) {
        std::error_code ec;
        fs::remove(m.rows_file(), ec);   // read back into NAME.h5: no longer needed
    }
}


fs::path ResultWriter::h5_path() const { return impl_->h5(); }
fs::path ResultWriter::csv_path() const { return impl_->csv(); }
fs::path ResultWriter::xdmf_path() const { return impl_->xdmf(); }

}  // namespace adem
