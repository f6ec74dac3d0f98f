// io/results.cpp -- snapshots and the result files (layout in results.hpp and paper/output-format.md).
#include "io/results.hpp"

#include "engine/step.hpp"

#include "core/check.hpp"
#include "core/provenance.hpp"
#include "io/history.hpp"
#include "io/hdf5_file.hpp"
#include "io/xdmf.hpp"

#include <chrono>
#include <ctime>
#include <set>
#include <stdexcept>
#include <system_error>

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
    return s;
}

namespace {

namespace fs = std::filesystem;

fs::path with_suffix(const fs::path& p, const char* suffix)
{
    fs::path out = p;
    out += suffix;
    return out;
}

fs::path partial(const fs::path& p) { return with_suffix(p, ".partial"); }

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

void put3(hid_t group, const std::string& name, const std::vector<Vec3>& v, const std::string& units,
          const std::string& meaning)
{
    h5::write_dataset<double>(group, name, flat(v), {v.size(), 3}, units);
    h5::write_meaning(group, name, meaning);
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
    for (const auto& [a, b] : s.bond_pair)
        require(a >= 0 && b >= 0 && static_cast<std::size_t>(a) < n && static_cast<std::size_t>(b) < n,
                "snapshot of step " + std::to_string(s.step) + ": bond (" + std::to_string(a) + ", "
                    + std::to_string(b) + ") names a ball outside 0.." + std::to_string(n));
}

// Names become HDF5 link names and CSV header fields.
void check_history(const History& h)
{
    std::set<std::string> seen;
    for (const HistoryColumn& c : h.columns) {
        require(!c.name.empty() && c.name != "." && c.name.find_first_of("/,\"\n\r") == std::string::npos,
                "history column \"" + c.name + "\": a name must be non-empty, without / , \" or newline");
        require(c.unit.find_first_of(",[]\"\n\r") == std::string::npos,
                "history column " + c.name + ": unit \"" + c.unit + "\" holds , [ ] \" or newline");
        require(seen.insert(c.name).second, "history column " + c.name + " appears twice");
    }
    for (std::size_t r = 0; r < h.rows.size(); ++r)
        require(h.rows[r].size() == h.columns.size(),
                "history row " + std::to_string(r) + " has " + std::to_string(h.rows[r].size())
                    + " values for " + std::to_string(h.columns.size()) + " columns");
}

}  // namespace

struct ResultWriter::Impl {
    fs::path stem;
    h5::Id file;
    h5::Id snapshots;
    std::vector<XdmfSnapshot> written;
    std::set<std::int64_t> steps;
    std::vector<fs::path> renamed;   // final files this writer produced
    bool finished = false;

    fs::path h5() const { return with_suffix(stem, ".h5"); }
    fs::path csv() const { return with_suffix(stem, ".csv"); }
    fs::path xdmf() const { return with_suffix(stem, ".xdmf"); }

    ~Impl()
    {
        if (finished) return;
        snapshots.reset();
        file.reset();
        std::error_code ec;   // best effort while unwinding
        for (const fs::path& p : {h5(), csv(), xdmf()}) fs::remove(partial(p), ec);
        for (const fs::path& p : renamed) fs::remove(p, ec);
    }

    void flush()
    {
        h5::check_status(H5Fflush(file.get(), H5F_SCOPE_LOCAL), "H5Fflush", partial(h5()).string());
    }
};

ResultWriter::ResultWriter(fs::path stem, const std::string& scene_text,
                           const std::map<std::string, std::string>& provenance)
    : impl_(std::make_unique<Impl>())
{
    require(!stem.filename().empty(), "result stem \"" + stem.string() + "\" has no file name");
    impl_->stem = std::move(stem);
    const fs::path dir = impl_->stem.parent_path();
    if (!dir.empty()) {
        std::error_code ec;
        fs::create_directories(dir, ec);
        if (ec) throw std::runtime_error("cannot create output directory " + dir.string() + ": " + ec.message());
    }
    for (const fs::path& p : {h5_path(), csv_path(), xdmf_path()}) {
        std::error_code ec;
        fs::remove(p, ec);
        fs::remove(partial(p), ec);
    }
    impl_->file = h5::create_file(partial(h5_path()));
    const hid_t root = impl_->file.get();
    h5::write_attribute(root, "scene", scene_text);

    std::map<std::string, std::string> prov = provenance;
    prov.try_emplace("program", "asphalt-dem");
    prov.try_emplace("version", program_version());
    prov.try_emplace("commit", build_commit());
    prov.try_emplace("build", build_description());
    prov.try_emplace("created", utc_now());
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
    std::vector<std::int32_t> pair;
    pair.reserve(2 * m);
    for (const auto& [a, bb] : s.bond_pair) pair.insert(pair.end(), {a, bb});
    h5::write_dataset<std::int32_t>(d, "pair", pair, {m, 2}, "-");
    h5::write_meaning(d, "pair", "ball ids (a, b) of each intact bond, a < b; its normal n points from a to b");
    put(d, "force_n", s.bond_force_n, "N", "normal force on ball a, compression positive (tension negative)");
    put3(d, "force_s", s.bond_force_s, "N", "shear force on ball a, in the bond plane");
    put(d, "moment_n", s.bond_moment_n, "N m", "twisting moment on ball a about n");
    put3(d, "moment_s", s.bond_moment_s, "N m", "bending moment on ball a, in the bond plane");
    put(d, "sigma_max", s.bond_sigma_max, "Pa", "largest tensile stress on the bond rim (seed Eq. 6), tension positive");
    put(d, "tau_max", s.bond_tau_max, "Pa", "largest shear stress on the bond rim (seed Eq. 7)");
    bonds.close("H5Gclose", "/snapshots/" + name + "/bonds");

    snap.close("H5Gclose", "/snapshots/" + name);
    impl_->flush();
    impl_->written.push_back({s.step, s.time, n, m});
}

void ResultWriter::finish(const History& history, const std::vector<Breakage>& breakages)
{
    require(!impl_->finished, "finish called twice");
    check_history(history);
    const hid_t root = impl_->file.get();

    h5::Id hist = h5::create_group(root, "history", /*track_order=*/true);
    for (std::size_t j = 0; j < history.columns.size(); ++j) {
        std::vector<double> column;
        column.reserve(history.rows.size());
        for (const auto& row : history.rows) column.push_back(row[j]);
        const HistoryColumn& c = history.columns[j];
        h5::write_dataset<double>(hist.get(), c.name, column, {column.size()}, c.unit);
        if (!c.meaning.empty()) h5::write_meaning(hist.get(), c.name, c.meaning);
    }
    hist.close("H5Gclose", "/history");

    const std::size_t k = breakages.size();
    std::vector<std::int64_t> step;
    std::vector<double> time, sigma, tau;
    std::vector<std::int32_t> a, b;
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
    }
    h5::Id brk = h5::create_group(root, "breakages");
    const hid_t g = brk.get();
    put(g, "step", step, "-", "step n in which the bond broke");
    put(g, "time", time, "s", "time t^n of the breakage");
    put(g, "a", a, "-", "ball id a of the bond (a < b)");
    put(g, "b", b, "-", "ball id b of the bond");
    h5::write_dataset<double>(g, "point", flat(point), {k, 3}, "m");
    h5::write_meaning(g, "point", "contact point of the bond at breakage, global frame");
    put(g, "mode", mode, "-", "0 none, 1 tension, 2 shear, 3 both");
    put(g, "sigma_max", sigma, "Pa", "largest tensile rim stress at breakage, tension positive");
    put(g, "tau_max", tau, "Pa", "largest shear rim stress at breakage");
    brk.close("H5Gclose", "/breakages");

    impl_->snapshots.close("H5Gclose", "/snapshots");
    h5::close_file(impl_->file, partial(h5_path()));

    write_history_csv(partial(csv_path()), history);
    write_xdmf(partial(xdmf_path()), h5_path().filename().string(), impl_->written);

    for (const fs::path& p : {h5_path(), csv_path(), xdmf_path()}) {
        fs::rename(partial(p), p);
        impl_->renamed.push_back(p);
    }
    impl_->finished = true;
}

fs::path ResultWriter::h5_path() const { return impl_->h5(); }
fs::path ResultWriter::csv_path() const { return impl_->csv(); }
fs::path ResultWriter::xdmf_path() const { return impl_->xdmf(); }

}  // namespace adem
