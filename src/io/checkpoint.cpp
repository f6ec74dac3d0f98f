// io/checkpoint.cpp -- World <-> HDF5 (see checkpoint.hpp for the layout).
//
// Every struct has one field list, Fields<T>::visit(obj, sink, prefix), calling
// sink(name, units, member[, meaning]) per member; the same list writes and reads,
// for const and non-const objects. A pair set is written by the generic table code
// from the field lists of its law's Params and State, so a new set is one line in
// for_each_pair_set() plus the field lists of its law.
#include "io/checkpoint.hpp"

#include "core/provenance.hpp"

#include "io/hdf5_file.hpp"
#include "io/output_files.hpp"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <fstream>
#include <sstream>
#include <limits>
#include <map>
#include <type_traits>

namespace adem {

namespace {

namespace fs = std::filesystem;

// ---- Field lists --------------------------------------------------------------------

template <class T> struct Fields;

// A Burger's channel (theory.md §5): translational (N/m, N s/m; N, m) or rotational.
template <class P, class F>
void channel_params(P& p, F& f, const std::string& pre, bool rotational)
{
    const char* k = rotational ? "N m/rad" : "N/m";
    const char* c = rotational ? "N m s/rad" : "N s/m";
    f(pre + "k_maxwell", k, p.k_maxwell);
    f(pre + "c_maxwell", c, p.c_maxwell);
    f(pre + "k_kelvin", k, p.k_kelvin);
    f(pre + "c_kelvin", c, p.c_kelvin);
}
template <class S, class F>
void channel_state(S& s, F& f, const std::string& pre, bool rotational)
{
    f(pre + "force", rotational ? "N m" : "N", s.force);
    f(pre + "u_kelvin", rotational ? "rad" : "m", s.u_kelvin);
}

template <> struct Fields<Material> {
    template <class O, class F> static void visit(O& m, F& f, const std::string& pre)
    {
        f(pre + "name", "-", m.name);
        f(pre + "density", "kg/m^3", m.density);
        f(pre + "contact_modulus", "Pa", m.contact_modulus);
        f(pre + "stiffness_ratio", "-", m.stiffness_ratio);
        f(pre + "friction", "-", m.friction);
    }
};

template <> struct Fields<Ball> {
    template <class O, class F> static void visit(O& b, F& f, const std::string& pre)
    {
        f(pre + "position", "m", b.position);
        f(pre + "velocity", "m/s", b.velocity, "v at the half step n - 1/2");
        f(pre + "spin", "rad/s", b.spin, "omega at the half step n - 1/2");
        f(pre + "orientation", "-", b.orientation, "unit quaternion w, x, y, z; body frame -> space frame");
        f(pre + "radius", "m", b.radius);
        f(pre + "mass", "kg", b.mass);
        f(pre + "inertia", "kg m^2", b.inertia);
        f(pre + "material", "-", b.material, "row of /materials");
        if constexpr (requires { b.clump; }) f(pre + "clump", "-", b.clump, "row of /clumps, -1: free ball");
        f(pre + "fixed", "-", b.fixed, "1: motion prescribed");
        f(pre + "applied_force", "N", b.applied_force);
        f(pre + "applied_moment", "N m", b.applied_moment);
    }
};

// A rigid clump (bodies/clump.hpp); constrained so this file builds with or without it.
template <class C>
concept ClumpLike = requires(C& c) { c.pebbles; c.body_offsets; c.angular_momentum; c.body_inertia; };
template <ClumpLike C> struct Fields<C> {
    template <class O, class F> static void visit(O& c, F& f, const std::string& pre)
    {
        f(pre + "pebbles", "-", c.pebbles, "rows of /balls; ragged, pebbles_count per clump");
        f(pre + "body_offsets", "m", c.body_offsets, "pebble centres in the body frame; ragged");
        f(pre + "position", "m", c.position, "centre of mass X^n");
        f(pre + "velocity", "m/s", c.velocity, "V at the half step n - 1/2");
        f(pre + "angular_momentum", "kg m^2/s", c.angular_momentum, "L at n - 1/2, space frame, about X");
        f(pre + "spin", "rad/s", c.spin, "omega at the half step n - 1/2");
        f(pre + "orientation", "-", c.orientation, "unit quaternion w, x, y, z; principal body frame -> space");
        f(pre + "body_inertia", "kg m^2", c.body_inertia, "principal moments");
        f(pre + "mass", "kg", c.mass);
        f(pre + "fixed", "-", c.fixed, "1: motion prescribed");
    }
};

template <> struct Fields<Wall> {
    template <class O, class F> static void visit(O& w, F& f, const std::string& pre)
    {
        f(pre + "name", "-", w.name);
        f(pre + "kind", "-", w.kind, "0 plane, 1 cylinder");
        f(pre + "point", "m", w.point);
        f(pre + "direction", "-", w.direction);
        f(pre + "radius", "m", w.radius);
        f(pre + "velocity", "m/s", w.velocity);
        f(pre + "k_n", "N/m", w.k_n);
        f(pre + "k_s", "N/m", w.k_s);
        f(pre + "friction", "-", w.friction);
        f(pre + "force", "N", w.force, "exerted on the wall by the balls, last step");
    }
};

template <> struct Fields<Settings> {
    template <class O, class F> static void visit(O& s, F& f, const std::string& pre)
    {
        f(pre + "dt", "s", s.dt, "in use");
        f(pre + "dt_fixed", "s", s.dt_fixed, "> 0: the fixed time step");
        f(pre + "dt_safety", "-", s.dt_safety, "> 0: dt = dt_safety x the estimated limit");
        f(pre + "dt_follows_estimate", "-", s.dt_follows_estimate, "with dt_safety: at every rebuild");
        f(pre + "local_damping", "-", s.local_damping);
        f(pre + "gravity", "m/s^2", s.gravity);
        f(pre + "allow_unstable_dt", "-", s.allow_unstable_dt);
        f(pre + "skin", "m", s.skin);
        f(pre + "energy_check_every", "-", s.energy_check_every);
        f(pre + "blowup_factor", "-", s.blowup_factor);
        f(pre + "threads", "-", s.threads);
        f(pre + "shear_projected", "-", s.shear_projected, "linear contacts carry F_s by projection");
        f(pre + "bond_only", "-", s.bond_only, "a bonded pair carries its bond alone (theory.md §6.3)");
    }
};

template <> struct Fields<EnergyLedger> {
    template <class O, class F> static void visit(O& e, F& f, const std::string& pre)
    {
        f(pre + "initial", "J", e.initial);
        f(pre + "work_in", "J", e.work_in);
        f(pre + "work_in_abs", "J", e.work_in_abs);
        f(pre + "damping", "J", e.damping);
    }
};

template <> struct Fields<BurgersContactSpec> {
    template <class O, class F> static void visit(O& s, F& f, const std::string& pre)
    {
        channel_params(s.normal, f, pre + "normal.", false);
        f(pre + "shear_ratio", "-", s.shear_ratio);
    }
};

template <> struct Fields<Breakage> {
    template <class O, class F> static void visit(O& b, F& f, const std::string& pre)
    {
        f(pre + "step", "-", b.step);
        f(pre + "time", "s", b.time);
        f(pre + "a", "-", b.a);
        f(pre + "b", "-", b.b);
        f(pre + "point", "m", b.point);
        f(pre + "mode", "-", b.mode, "0 none, 1 tension, 2 shear, 3 both");
        f(pre + "sigma_max", "Pa", b.sigma_max);
        f(pre + "tau_max", "Pa", b.tau_max);
    }
};

// The World's own scalars (a view: World is not one record).
struct WorldScalars {};
template <> struct Fields<WorldScalars> {
    template <class O, class F> static void visit(O& w, F& f, const std::string& pre)
    {
        f(pre + "time", "s", w.time);
        f(pre + "step", "-", w.step);
        f(pre + "prepared", "-", w.prepared);
        f(pre + "ball_ball_law", "-", w.ball_ball_law, "0 none, 1 linear, 2 burgers");
        f(pre + "ball_wall_law", "-", w.ball_wall_law, "0 none, 1 linear");
    }
};
struct DetectionScalars {};
template <> struct Fields<DetectionScalars> {
    template <class O, class F> static void visit(O& w, F& f, const std::string& pre)
    {
        f(pre + "needs_detection", "-", w.needs_detection);
        f(pre + "skin", "m", w.skin, "in use");
        f(pre + "detections", "-", w.detections, "rebuilds so far");
    }
};

// Laws: Params and State.
template <> struct Fields<LinearContact::Params> {
    template <class O, class F> static void visit(O& p, F& f, const std::string& pre)
    {
        f(pre + "k_n", "N/m", p.k_n);
        f(pre + "k_s", "N/m", p.k_s);
        f(pre + "mu", "-", p.mu);
    }
};
template <> struct Fields<LinearContact::State> {
    template <class O, class F> static void visit(O& s, F& f, const std::string& pre)
    {
        f(pre + "shear_force", "N", s.shear_force);
        f(pre + "normal", "-", s.normal, "plane of shear_force; zero: no memory");
    }
};

template <> struct Fields<ParallelBond::Params> {
    template <class O, class F> static void visit(O& p, F& f, const std::string& pre)
    {
        f(pre + "k_n", "Pa/m", p.k_n);
        f(pre + "k_s", "Pa/m", p.k_s);
        f(pre + "radius", "m", p.radius);
        f(pre + "area", "m^2", p.area);
        f(pre + "inertia", "m^4", p.inertia);
        f(pre + "polar", "m^4", p.polar);
        f(pre + "sigma_c", "Pa", p.sigma_c);
        f(pre + "tau_c", "Pa", p.tau_c);
    }
};
template <> struct Fields<ParallelBond::State> {
    template <class O, class F> static void visit(O& s, F& f, const std::string& pre)
    {
        f(pre + "force_n", "N", s.force_n, "compression positive");
        f(pre + "force_s", "N", s.force_s);
        f(pre + "moment_n", "N m", s.moment_n);
        f(pre + "moment_s", "N m", s.moment_s);
        f(pre + "normal", "-", s.normal, "plane of the stored vectors; zero: new");
    }
};

template <> struct Fields<BurgersBond::Params> {
    template <class O, class F> static void visit(O& p, F& f, const std::string& pre)
    {
        channel_params(p.normal, f, pre + "normal.", false);
        channel_params(p.shear, f, pre + "shear.", false);
        channel_params(p.twist, f, pre + "twist.", true);
        channel_params(p.bending, f, pre + "bending.", true);
        f(pre + "radius", "m", p.radius);
        f(pre + "area", "m^2", p.area);
        f(pre + "inertia", "m^4", p.inertia);
        f(pre + "polar", "m^4", p.polar);
        f(pre + "sigma_c", "Pa", p.sigma_c);
        f(pre + "tau_c", "Pa", p.tau_c);
    }
};
template <> struct Fields<BurgersBond::State> {
    template <class O, class F> static void visit(O& s, F& f, const std::string& pre)
    {
        channel_state(s.normal, f, pre + "normal.", false);
        channel_state(s.shear, f, pre + "shear.", false);
        channel_state(s.twist, f, pre + "twist.", true);
        channel_state(s.bending, f, pre + "bending.", true);
        f(pre + "normal_dir", "-", s.normal_dir, "plane of the stored vectors; zero: new");
    }
};

template <> struct Fields<BurgersContact::Params> {
    template <class O, class F> static void visit(O& p, F& f, const std::string& pre)
    {
        channel_params(p.normal, f, pre + "normal.", false);
        channel_params(p.shear, f, pre + "shear.", false);
        f(pre + "mu", "-", p.mu);
    }
};
template <> struct Fields<BurgersContact::State> {
    template <class O, class F> static void visit(O& s, F& f, const std::string& pre)
    {
        channel_state(s.normal, f, pre + "normal.", false);
        channel_state(s.shear, f, pre + "shear.", false);
        f(pre + "overlap", "m", s.overlap, "U_n at the last update");
        f(pre + "gap", "m", s.gap, "surface beyond the normal channel's free end; > 0: no force");
        f(pre + "normal_dir", "-", s.normal_dir, "plane of the stored vectors; zero: no memory");
    }
};

// A field added to a law without a line above would silently restart from zero: the
// sizes below fail to compile first (all members are doubles and Vec3s).
static_assert(sizeof(LinearContact::Params) == 3 * sizeof(double), "update Fields<LinearContact::Params>");
static_assert(sizeof(LinearContact::State) == 6 * sizeof(double), "update Fields<LinearContact::State>");
static_assert(sizeof(ParallelBond::Params) == 8 * sizeof(double), "update Fields<ParallelBond::Params>");
static_assert(sizeof(ParallelBond::State) == 11 * sizeof(double), "update Fields<ParallelBond::State>");
static_assert(sizeof(BurgersChannel::Params) == 4 * sizeof(double), "update channel_params()");
static_assert(sizeof(BurgersBond::Params) == 22 * sizeof(double), "update Fields<BurgersBond::Params>");
static_assert(sizeof(BurgersBond::State) == 19 * sizeof(double), "update Fields<BurgersBond::State>");
static_assert(sizeof(BurgersContact::Params) == 9 * sizeof(double), "update Fields<BurgersContact::Params>");
static_assert(sizeof(BurgersContact::State) == 13 * sizeof(double), "update Fields<BurgersContact::State>");
static_assert(sizeof(EnergyLedger) == 4 * sizeof(double), "update Fields<EnergyLedger>");

template <class Law> struct Fields<BallPair<Law>> {
    template <class O, class F> static void visit(O& p, F& f, const std::string& pre)
    {
        f(pre + "a", "-", p.a, "ball, a < b");
        f(pre + "b", "-", p.b, "ball");
        Fields<typename Law::Params>::visit(p.params, f, pre + "params/");
        Fields<typename Law::State>::visit(p.state, f, pre + "state/");
    }
};
template <class Law> struct Fields<WallPair<Law>> {
    template <class O, class F> static void visit(O& p, F& f, const std::string& pre)
    {
        f(pre + "wall", "-", p.wall, "row of /walls");
        f(pre + "ball", "-", p.ball, "row of /balls");
        Fields<typename Law::Params>::visit(p.params, f, pre + "params/");
        Fields<typename Law::State>::visit(p.state, f, pre + "state/");
    }
};

// Every pair set of the World, each under its own group: one line per set.
template <class W, class Fn>
void for_each_pair_set(W& w, Fn&& fn)
{
    fn("contacts", w.contacts);
    fn("burgers_contacts", w.burgers_contacts);
    fn("wall_contacts", w.wall_contacts);
    fn("bonds", w.bonds);
    fn("burgers_bonds", w.burgers_bonds);
}

// ---- Element kinds ------------------------------------------------------------------

template <class E> constexpr int enum_values = 0;   // how many values; a new enum must say
template <> constexpr int enum_values<Wall::Kind> = 2;
template <> constexpr int enum_values<BreakMode> = 4;
template <> constexpr int enum_values<BallBallLaw> = 3;

enum class Kind { real, integer, text, ragged };

template <class T> struct Element {
    static_assert(std::is_integral_v<T> || std::is_enum_v<T>, "no checkpoint element for this type");
    static_assert(!std::is_enum_v<T> || enum_values<T> > 0, "set enum_values<> for this enum");
    static constexpr Kind kind = Kind::integer;
    static constexpr int width = 1;
    static hid_t file()
    {
        if constexpr (std::is_same_v<T, bool> || std::is_enum_v<T>) return H5T_STD_U8LE;
        else if constexpr (sizeof(T) == 4) return H5T_STD_I32LE;
        else return H5T_STD_I64LE;
    }
    static std::int64_t to_int(const T& v) { return static_cast<std::int64_t>(v); }
    static bool from_int(std::int64_t i, T& v)   // false: out of range
    {
        if constexpr (std::is_same_v<T, bool>) {
            if (i != 0 && i != 1) return false;
        } else if constexpr (std::is_enum_v<T>) {
            if (i < 0 || i >= enum_values<T>) return false;
        } else {
            if (i < std::numeric_limits<T>::min() || i > std::numeric_limits<T>::max()) return false;
        }
        v = static_cast<T>(i);
        return true;
    }
};
template <> struct Element<double> {
    static constexpr Kind kind = Kind::real;
    static constexpr int width = 1;
    static void put(const double& v, std::vector<double>& out) { out.push_back(v); }
    static void get(double& v, const double* in) { v = in[0]; }
};
template <> struct Element<Vec3> {
    static constexpr Kind kind = Kind::real;
    static constexpr int width = 3;
    static void put(const Vec3& v, std::vector<double>& out) { out.insert(out.end(), {v.x(), v.y(), v.z()}); }
    static void get(Vec3& v, const double* in) { v = Vec3(in[0], in[1], in[2]); }
};
template <> struct Element<Quat> {
    static constexpr Kind kind = Kind::real;
    static constexpr int width = 4;
    static void put(const Quat& q, std::vector<double>& out) { out.insert(out.end(), {q.w(), q.x(), q.y(), q.z()}); }
    static void get(Quat& q, const double* in) { q = Quat(in[0], in[1], in[2], in[3]); }
};
template <class T> struct Element<std::vector<T>> {   // a list per row: flattened + count
    static constexpr Kind kind = Kind::ragged;
    static constexpr int width = Element<T>::width;
    using Inner = Element<T>;
};
template <> struct Element<std::string> {
    static constexpr Kind kind = Kind::text;
    static constexpr int width = 1;
};

// ---- Errors -------------------------------------------------------------------------

[[noreturn]] void bad(const fs::path& file, const std::string& dataset, const std::string& what)
{
    throw CheckpointError("checkpoint " + file.string() + ": " + (dataset.empty() ? "" : dataset + ": ") + what);
}

// ---- Tables: one dataset per column -------------------------------------------------

struct Column {
    std::string name, units, meaning;
    Kind kind = Kind::real;
    int width = 1;
    hid_t file_type = H5I_INVALID_HID;   // integers
    std::vector<double> real;
    std::vector<std::int64_t> integer;
    std::vector<std::string> text;
    Kind inner = Kind::real;             // ragged: kind of the elements
    std::vector<std::int64_t> count;     // ragged: elements per row
    std::vector<std::size_t> start;      // ragged, read: first element of each row
};

struct Registrar {   // the columns of a record type, from a default-constructed one
    std::vector<Column>& cols;
    template <class T>
    void operator()(const std::string& name, const char* units, const T&, const char* meaning = "")
    {
        using E = Element<std::remove_cv_t<T>>;
        for (const Column& c : cols) require(c.name != name, "checkpoint field " + name + " listed twice");
        Column c;
        c.name = name;
        c.units = units;
        c.meaning = meaning;
        c.kind = E::kind;
        c.width = E::width;
        if constexpr (E::kind == Kind::integer) c.file_type = E::file();
        if constexpr (E::kind == Kind::ragged) {
            c.inner = E::Inner::kind;
            static_assert(E::Inner::kind == Kind::real || E::Inner::kind == Kind::integer, "no ragged strings");
            if constexpr (E::Inner::kind == Kind::integer) c.file_type = E::Inner::file();
        }
        cols.push_back(std::move(c));
    }
};

template <class Rec>
std::vector<Column> columns_of()
{
    std::vector<Column> cols;
    Registrar r{cols};
    const Rec proto{};
    Fields<Rec>::visit(proto, r, "");
    return cols;
}

struct Appender {    // one row into the columns
    std::vector<Column>& cols;
    std::size_t j = 0;
    template <class T>
    void operator()(const std::string&, const char*, const T& v, const char* = "")
    {
        using E = Element<std::remove_cv_t<T>>;
        Column& c = cols[j++];
        if constexpr (E::kind == Kind::real) E::put(v, c.real);
        else if constexpr (E::kind == Kind::integer) c.integer.push_back(E::to_int(v));
        else if constexpr (E::kind == Kind::ragged) {
            c.count.push_back(static_cast<std::int64_t>(v.size()));
            for (const auto& x : v) {
                if constexpr (E::Inner::kind == Kind::real) E::Inner::put(x, c.real);
                else c.integer.push_back(E::Inner::to_int(x));
            }
        } else c.text.push_back(v);
    }
};

struct Assigner {    // row i of the columns into a record
    const std::vector<Column>& cols;
    std::size_t i;
    const fs::path& file;
    const std::string& group;
    std::size_t j = 0;
    template <class T>
    void operator()(const std::string&, const char*, T& v, const char* = "")
    {
        using E = Element<T>;
        const Column& c = cols[j++];
        if constexpr (E::kind == Kind::real) E::get(v, c.real.data() + i * static_cast<std::size_t>(c.width));
        else if constexpr (E::kind == Kind::integer) {
            if (!E::from_int(c.integer[i], v))
                bad(file, group + "/" + c.name, "row " + std::to_string(i) + ": value " + std::to_string(c.integer[i])
                                                + " out of range");
        } else if constexpr (E::kind == Kind::ragged) {
            v.resize(static_cast<std::size_t>(c.count[i]));
            const std::size_t w = static_cast<std::size_t>(c.width);
            for (std::size_t k = 0; k < v.size(); ++k) {
                const std::size_t at = c.start[i] + k;
                if constexpr (E::Inner::kind == Kind::real) E::Inner::get(v[k], c.real.data() + at * w);
                else if (!E::Inner::from_int(c.integer[at], v[k]))
                    bad(file, group + "/" + c.name, "element " + std::to_string(at) + ": value "
                                                        + std::to_string(c.integer[at]) + " out of range");
            }
        } else v = c.text[i];
    }
};

// Writes the meaning attribute of a just-written dataset.
void write_meaning(hid_t parent, const std::string& name, const std::string& meaning)
{
    if (meaning.empty()) return;
    h5::Id set(h5::check_id(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), "H5Dopen2", name), H5Dclose);
    h5::write_attribute(set.get(), "meaning", meaning);
    set.close("H5Dclose", name);
}

// The group holding `name` ("params/k_n" -> the params subgroup), created on first use.
struct Subgroups {
    hid_t root;
    std::map<std::string, h5::Id> open;
    std::pair<hid_t, std::string> locate(const std::string& name)
    {
        const std::size_t slash = name.rfind('/');
        if (slash == std::string::npos) return {root, name};
        const std::string dir = name.substr(0, slash);
        auto it = open.find(dir);
        if (it == open.end()) it = open.emplace(dir, h5::create_group(root, dir)).first;
        return {it->second.get(), name.substr(slash + 1)};
    }
    void close()
    {
        for (auto& [dir, id] : open) id.close("H5Gclose", dir);
    }
};

template <class Rec>
void write_table(hid_t parent, const std::string& group, const std::vector<Rec>& rows)
{
    std::vector<Column> cols = columns_of<Rec>();
    for (const Rec& r : rows) {
        Appender a{cols};
        Fields<Rec>::visit(r, a, "");
    }
    const hsize_t n = rows.size();
    h5::Id g = h5::create_group(parent, group, /*track_order=*/true);
    h5::write_attribute(g.get(), "rows", static_cast<std::int64_t>(n));
    Subgroups sub{g.get(), {}};
    for (const Column& c : cols) {
        const auto [where, leaf] = sub.locate(c.name);
        if (c.kind == Kind::real) {
            std::vector<hsize_t> dims{n};
            if (c.width > 1) dims.push_back(static_cast<hsize_t>(c.width));
            h5::write_dataset(where, leaf, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, c.real.data(), c.real.size(), dims,
                              c.units);
        } else if (c.kind == Kind::integer) {
            h5::write_dataset(where, leaf, c.file_type, H5T_NATIVE_INT64, c.integer.data(), c.integer.size(), {n},
                              c.units);
        } else if (c.kind == Kind::ragged) {
            const hsize_t m = c.inner == Kind::real ? c.real.size() / static_cast<std::size_t>(c.width) : c.integer.size();
            std::vector<hsize_t> dims{m};
            if (c.width > 1) dims.push_back(static_cast<hsize_t>(c.width));
            if (c.inner == Kind::real)
                h5::write_dataset(where, leaf, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, c.real.data(), c.real.size(), dims,
                                  c.units);
            else
                h5::write_dataset(where, leaf, c.file_type, H5T_NATIVE_INT64, c.integer.data(), c.integer.size(),
                                  dims, c.units);
            h5::write_dataset(where, leaf + "_count", H5T_STD_I64LE, H5T_NATIVE_INT64, c.count.data(), c.count.size(),
                              {n}, "-");
        } else {
            h5::write_strings(where, leaf, c.text, c.units);
        }
        write_meaning(where, leaf, c.meaning);
    }
    sub.close();
    g.close("H5Gclose", group);
}

// Reads from one file; every failure names the file and the dataset.
struct Reader {
    hid_t root;
    fs::path file;

    void require_dataset(const std::string& path) const
    {
        if (!h5::exists(root, path)) bad(file, "/" + path, "missing dataset (not a complete checkpoint of this format)");
    }

    // Shape check: {rows} for width 1, {rows, width} otherwise; returns rows.
    std::size_t rows_of(const std::string& path, int width, bool scalar_ok = false) const
    {
        require_dataset(path);
        const h5::DatasetInfo info = h5::dataset_info(root, path);
        if (scalar_ok && info.dims.empty()) return 1;
        const bool ok = width == 1 ? info.dims.size() == 1
                                   : info.dims.size() == 2 && info.dims[1] == static_cast<hsize_t>(width);
        if (!ok) bad(file, "/" + path, "wrong shape (expected " + std::string(width == 1 ? "N" : "N x ")
                                           + (width == 1 ? "" : std::to_string(width)) + ")");
        return static_cast<std::size_t>(info.dims[0]);
    }

    template <class Rec>
    std::vector<Rec> table(const std::string& group) const
    {
        std::vector<Column> cols = columns_of<Rec>();
        std::size_t n = 0;
        for (std::size_t j = 0; j < cols.size(); ++j) {
            Column& c = cols[j];
            const std::string path = group + "/" + c.name;
            // Columns added after format 2 began: a file without one was written before the
            // field existed, when every record held its default, zero.
            static const char* const added_later[] = {"burgers_contacts/state/gap"};
            if (j > 0 && c.kind == Kind::real && !h5::exists(root, path)
                && std::find(std::begin(added_later), std::end(added_later), path) != std::end(added_later)) {
                c.real.assign(n * static_cast<std::size_t>(c.width), 0.0);
                continue;
            }
            const std::size_t rows = c.kind == Kind::ragged ? rows_of(path + "_count", 1) : rows_of(path, c.width);
            if (j == 0) n = rows;
            else if (rows != n)
                bad(file, "/" + path, std::to_string(rows) + " rows, /" + group + "/" + cols[0].name + " has "
                                         + std::to_string(n));
            if (c.kind == Kind::real) {
                c.real.resize(rows * static_cast<std::size_t>(c.width));
                h5::read_dataset(root, path, H5T_NATIVE_DOUBLE, c.real.data(), c.real.size());
            } else if (c.kind == Kind::integer) {
                c.integer.resize(rows);
                h5::read_dataset(root, path, H5T_NATIVE_INT64, c.integer.data(), rows);
            } else if (c.kind == Kind::ragged) {
                c.count.resize(rows);
                h5::read_dataset(root, path + "_count", H5T_NATIVE_INT64, c.count.data(), rows);
                std::size_t total = 0;
                for (std::int64_t k : c.count) {
                    if (k < 0) bad(file, "/" + path + "_count", "negative count");
                    c.start.push_back(total);
                    total += static_cast<std::size_t>(k);
                }
                const std::size_t m = rows_of(path, c.width);
                if (m != total)
                    bad(file, "/" + path, std::to_string(m) + " elements, /" + path + "_count sums to "
                                             + std::to_string(total));
                if (c.inner == Kind::real) {
                    c.real.resize(m * static_cast<std::size_t>(c.width));
                    h5::read_dataset(root, path, H5T_NATIVE_DOUBLE, c.real.data(), c.real.size());
                } else {
                    c.integer.resize(m);
                    h5::read_dataset(root, path, H5T_NATIVE_INT64, c.integer.data(), m);
                }
            } else {
                c.text = h5::read_strings(root, path);
            }
        }
        std::vector<Rec> out(n);
        for (std::size_t i = 0; i < n; ++i) {
            Assigner a{cols, i, file, "/" + group};
            Fields<Rec>::visit(out[i], a, "");
        }
        return out;
    }

    std::vector<Vec3> vectors(const std::string& path) const
    {
        const std::size_t n = rows_of(path, 3);
        std::vector<double> flat(3 * n);
        h5::read_dataset(root, path, H5T_NATIVE_DOUBLE, flat.data(), flat.size());
        std::vector<Vec3> out(n);
        for (std::size_t i = 0; i < n; ++i) out[i] = Vec3(flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]);
        return out;
    }
};

void write_vectors(hid_t parent, const std::string& name, const std::vector<Vec3>& v, const std::string& units)
{
    std::vector<double> flat;
    flat.reserve(3 * v.size());
    for (const Vec3& x : v) Element<Vec3>::put(x, flat);
    h5::write_dataset<double>(parent, name, flat, {v.size(), 3}, units);
}

// ---- Records: one scalar dataset per field ------------------------------------------

struct ScalarWriter {
    hid_t group;
    template <class T>
    void operator()(const std::string& name, const char* units, const T& v, const char* meaning = "")
    {
        using E = Element<std::remove_cv_t<T>>;
        if constexpr (E::kind == Kind::real) {
            std::vector<double> flat;
            E::put(v, flat);
            if (E::width == 1) h5::write_scalar(group, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, flat.data(), units);
            else h5::write_dataset<double>(group, name, flat, {flat.size()}, units);
        } else if constexpr (E::kind == Kind::integer) {
            const std::int64_t i = E::to_int(v);
            h5::write_scalar(group, name, E::file(), H5T_NATIVE_INT64, &i, units);
        } else {
            static_assert(E::kind != Kind::text, "no string scalars");
        }
        write_meaning(group, name, meaning);
    }
};

struct ScalarReader {
    const Reader& r;
    std::string group;
    template <class T>
    void operator()(const std::string& name, const char*, T& v, const char* = "")
    {
        using E = Element<T>;
        const std::string path = group + "/" + name;
        // Settings added after format 2 began: a file without one was made with its default
        // (the behaviour before it existed), which the record already holds.
        static const char* const added_later[] = {"settings/shear_projected", "settings/bond_only"};
        if (std::find(std::begin(added_later), std::end(added_later), path) != std::end(added_later)
            && !h5::exists(r.root, path))
            return;
        r.require_dataset(path);
        const h5::DatasetInfo info = h5::dataset_info(r.root, path);
        const bool shape_ok = E::width == 1 ? info.dims.empty()
                                            : info.dims.size() == 1 && info.dims[0] == static_cast<hsize_t>(E::width);
        if (!shape_ok) bad(r.file, "/" + path, "wrong shape");
        if constexpr (E::kind == Kind::real) {
            double flat[4];
            h5::read_dataset(r.root, path, H5T_NATIVE_DOUBLE, flat, E::width);
            E::get(v, flat);
        } else if constexpr (E::kind == Kind::integer) {
            std::int64_t i = 0;
            h5::read_dataset(r.root, path, H5T_NATIVE_INT64, &i, 1);
            if (!E::from_int(i, v)) bad(r.file, "/" + path, "value " + std::to_string(i) + " out of range");
        }
    }
};

template <class Rec, class O>
void write_record(hid_t parent, const std::string& group, const O& obj)
{
    h5::Id g = h5::create_group(parent, group, /*track_order=*/true);
    ScalarWriter s{g.get()};
    Fields<Rec>::visit(obj, s, "");
    g.close("H5Gclose", group);
}

template <class Rec, class O>
void read_record(const Reader& r, const std::string& group, O& obj)
{
    ScalarReader s{r, group};
    Fields<Rec>::visit(obj, s, "");
}

// ---- Consistency --------------------------------------------------------------------

// What the engine indexes without checking; a file that breaks it would crash a run.
template <class W>
void check_consistency(const W& w, const fs::path& file)
{
    const auto n = static_cast<std::int64_t>(w.balls.size());
    auto ball_ok = [&](std::int64_t i) { return i >= 0 && i < n; };
    for (std::size_t i = 0; i < w.balls.size(); ++i)
        if (w.balls[i].material < 0 || static_cast<std::size_t>(w.balls[i].material) >= w.materials.size())
            bad(file, "/balls/material", "row " + std::to_string(i) + ": no such material");
    auto pairs = [&](const char* name, const auto& set) {
        for (std::size_t k = 0; k < set.size(); ++k) {
            const auto& p = set[k];
            bool ok;
            if constexpr (requires { p.wall; })
                ok = ball_ok(p.ball) && p.wall >= 0 && static_cast<std::size_t>(p.wall) < w.walls.size();
            else ok = ball_ok(p.a) && ball_ok(p.b) && p.a < p.b;
            if (!ok) bad(file, std::string("/") + name, "row " + std::to_string(k) + ": invalid pair key");
        }
    };
    for_each_pair_set(w, pairs);
    for (std::size_t k = 0; k < w.breakages.size(); ++k)
        if (!ball_ok(w.breakages[k].a) || !ball_ok(w.breakages[k].b))
            bad(file, "/breakages", "row " + std::to_string(k) + ": invalid pair key");
    if constexpr (requires { w.clumps; }) {
        const auto nc = static_cast<std::int64_t>(w.clumps.size());
        for (std::size_t i = 0; i < w.balls.size(); ++i)
            if (w.balls[i].clump < -1 || w.balls[i].clump >= nc)
                bad(file, "/balls/clump", "row " + std::to_string(i) + ": no such clump");
        for (std::size_t k = 0; k < w.clumps.size(); ++k) {
            const auto& c = w.clumps[k];
            bool ok = c.body_offsets.size() == c.pebbles.size();
            for (BallId p : c.pebbles) ok = ok && ball_ok(p) && w.balls[p].clump == static_cast<int>(k);
            if (!ok) bad(file, "/clumps/pebbles", "clump " + std::to_string(k) + ": pebbles do not match /balls/clump");
        }
        const std::size_t cl = w.clump_force.size();
        if ((cl != 0 && cl != w.clumps.size()) || w.clump_moment.size() != cl || w.clump_net_force.size() != cl
            || w.clump_net_moment.size() != cl)
            bad(file, "/loads", "per-clump load arrays do not match the " + std::to_string(w.clumps.size()) + " clumps");
    }
    const std::size_t nb = w.balls.size();
    const std::size_t loads = w.force.size();
    if ((loads != 0 && loads != nb) || w.moment.size() != loads || w.net_force.size() != loads
        || w.net_moment.size() != loads || (w.prepared && loads != nb))
        bad(file, "/loads", "per-ball load arrays do not match the " + std::to_string(nb) + " balls");
    if (!w.needs_detection
        && (w.positions_at_detection.size() != nb || w.wall_points_at_detection.size() != w.walls.size()))
        bad(file, "/detection", "positions at detection do not match the balls and walls");
}

constexpr const char* format_name = "asphalt-dem checkpoint";

void write_progress(hid_t root, const CheckpointInfo::RunProgress& p,
                    const std::function<void(std::int64_t)>& fill_run)
{
    h5::Id g = h5::create_group(root, "run", /*track_order=*/true);
    h5::write_attribute(g.get(), "step", p.step);
    h5::write_attribute(g.get(), "schedule_next", static_cast<std::int64_t>(p.schedule_next));
    h5::write_attribute(g.get(), "history_file", p.history_file);
    h5::write_attribute(g.get(), "history_rows", p.history_rows);
    h5::write_attribute(g.get(), "history_checksum", p.history_checksum);
    h5::write_strings(g.get(), "history_columns", p.history_columns);
    static_assert(std::is_same_v<hid_t, std::int64_t>, "fill_run passes an hid_t as std::int64_t");
    if (fill_run) fill_run(g.get());
    g.close("H5Gclose", "/run");
}

CheckpointInfo::RunProgress read_progress(const Reader& r)
{
    CheckpointInfo::RunProgress p;
    h5::Id g = h5::open_group(r.root, "run");
    p.step = h5::read_int_attribute(g.get(), "step");
    const std::int64_t next = h5::read_int_attribute(g.get(), "schedule_next");
    if (p.step < 0 || next < 0) bad(r.file, "/run", "negative step or schedule_next");
    p.schedule_next = static_cast<std::size_t>(next);
    p.history_file = h5::read_string_attribute(g.get(), "history_file");
    p.history_rows = h5::read_int_attribute(g.get(), "history_rows");
    p.history_checksum = h5::read_string_attribute(g.get(), "history_checksum");
    if (p.history_rows < 0) bad(r.file, "/run", "negative history_rows");
    p.history_columns = h5::read_strings(g.get(), "history_columns");
    return p;
}

template <class W>
void write_world(hid_t root, const W& w, const CheckpointInfo& info, const std::function<void(std::int64_t)>& fill_run)
{
    h5::write_attribute(root, "format", std::string(format_name));
    h5::write_attribute(root, "format_version", checkpoint_format_version);
    h5::write_attribute(root, "adem_version", std::string(program_version()));
    h5::write_attribute(root, "adem_commit", std::string(build_commit()));
    h5::write_attribute(root, "created", utc_now());
    h5::write_attribute(root, "scene", info.scene);
    h5::write_attribute(root, "seed", info.seed);
    h5::write_attribute(root, "note", info.note);

    write_record<WorldScalars>(root, "world", w);
    write_record<Settings>(root, "settings", w.settings);
    write_record<EnergyLedger>(root, "energy", w.energy);
    write_record<BurgersContactSpec>(root, "burgers_contact", w.burgers_contact);
    write_table(root, "materials", w.materials);
    write_table(root, "balls", w.balls);
    write_table(root, "walls", w.walls);
    if constexpr (requires { w.clumps; }) write_table(root, "clumps", w.clumps);
    {
        h5::Id g = h5::create_group(root, "loads", true);
        write_vectors(g.get(), "force", w.force, "N");
        write_vectors(g.get(), "moment", w.moment, "N m");
        write_vectors(g.get(), "net_force", w.net_force, "N");
        write_vectors(g.get(), "net_moment", w.net_moment, "N m");
        if constexpr (requires { w.clump_force; }) {
            write_vectors(g.get(), "clump_force", w.clump_force, "N");
            write_vectors(g.get(), "clump_moment", w.clump_moment, "N m");
            write_vectors(g.get(), "clump_net_force", w.clump_net_force, "N");
            write_vectors(g.get(), "clump_net_moment", w.clump_net_moment, "N m");
        }
        g.close("H5Gclose", "/loads");
    }
    {
        h5::Id g = h5::create_group(root, "detection", true);
        ScalarWriter s{g.get()};
        Fields<DetectionScalars>::visit(w, s, "");
        write_vectors(g.get(), "positions_at_detection", w.positions_at_detection, "m");
        write_vectors(g.get(), "wall_points_at_detection", w.wall_points_at_detection, "m");
        g.close("H5Gclose", "/detection");
    }
    for_each_pair_set(w, [&](const char* name, const auto& set) { write_table(root, name, set); });
    write_table(root, "breakages", w.breakages);
    if (info.progress) write_progress(root, *info.progress, fill_run);
}

template <class W>
W read_world(const Reader& r, CheckpointInfo* info)
{
    const hid_t root = r.root;
    if (!h5::has_attribute(root, "format") || h5::read_string_attribute(root, "format") != format_name)
        bad(r.file, "/", "not an asphalt-dem checkpoint (attribute format missing or different)");
    if (!h5::has_attribute(root, "format_version")) bad(r.file, "/", "attribute format_version missing");
    const std::int64_t version = h5::read_int_attribute(root, "format_version");
    if (version != checkpoint_format_version)
        bad(r.file, "/", "format_version " + std::to_string(version) + ", this build reads "
                             + std::to_string(checkpoint_format_version));
    if (info) {
        info->version = h5::read_string_attribute(root, "adem_version");
        info->commit = h5::read_string_attribute(root, "adem_commit");
        info->scene = h5::read_string_attribute(root, "scene");
        info->seed = h5::read_uint_attribute(root, "seed");
        info->note = h5::read_string_attribute(root, "note");
        info->progress.reset();
        if (h5::exists(root, "run")) info->progress = read_progress(r);
    }

    W w;
    read_record<WorldScalars>(r, "world", w);
    read_record<Settings>(r, "settings", w.settings);
    read_record<EnergyLedger>(r, "energy", w.energy);
    read_record<BurgersContactSpec>(r, "burgers_contact", w.burgers_contact);
    w.materials = r.table<Material>("materials");
    w.balls = r.table<Ball>("balls");
    w.walls = r.table<Wall>("walls");
    if constexpr (requires { w.clumps; }) w.clumps = r.table<typename decltype(w.clumps)::value_type>("clumps");
    w.force = r.vectors("loads/force");
    w.moment = r.vectors("loads/moment");
    w.net_force = r.vectors("loads/net_force");
    w.net_moment = r.vectors("loads/net_moment");
    if constexpr (requires { w.clump_force; }) {
        w.clump_force = r.vectors("loads/clump_force");
        w.clump_moment = r.vectors("loads/clump_moment");
        w.clump_net_force = r.vectors("loads/clump_net_force");
        w.clump_net_moment = r.vectors("loads/clump_net_moment");
    }
    {
        ScalarReader s{r, "detection"};
        Fields<DetectionScalars>::visit(w, s, "");
    }
    w.positions_at_detection = r.vectors("detection/positions_at_detection");
    w.wall_points_at_detection = r.vectors("detection/wall_points_at_detection");
    for_each_pair_set(w, [&](const char* name, auto& set) {
        set = r.table<std::decay_t<decltype(set[0])>>(name);
    });
    w.breakages = r.table<Breakage>("breakages");
    check_consistency(w, r.file);
    return w;
}

// ---- The user block: format, build and checksum --------------------------------------

constexpr hsize_t header_bytes = 512;
constexpr const char* header_magic = "asphalt-dem checkpoint\n";

// FNV-1a 64 of the bytes of `file` from `offset` to its end, and their number.
std::pair<std::string, std::uint64_t> payload_checksum(const fs::path& file, hsize_t offset)
{
    std::ifstream in(file, std::ios::binary);
    in.seekg(static_cast<std::streamoff>(offset));
    Fnv1a64 sum;
    std::uint64_t bytes = 0;
    std::vector<char> buf(1 << 16);
    while (in) {
        in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
        const auto n = static_cast<std::size_t>(in.gcount());
        sum.add(buf.data(), n);
        bytes += n;
    }
    return {sum.hex(), bytes};
}

void write_header(const fs::path& file)
{
    const auto [sum, bytes] = payload_checksum(file, header_bytes);
    std::string h = std::string(header_magic) + "format_version " + std::to_string(checkpoint_format_version)
                    + "\nversion " + program_version() + "\ncommit " + build_commit() + "\npayload_bytes "
                    + std::to_string(bytes) + "\nfnv1a64 " + sum + "\n";
    require(h.size() < header_bytes, "checkpoint header longer than its user block");
    h.resize(header_bytes, '\0');
    std::fstream out(file, std::ios::binary | std::ios::in | std::ios::out);
    out.write(h.data(), static_cast<std::streamsize>(h.size()));
    out.close();
    if (!out) throw std::runtime_error("cannot write the checksum header of " + file.string());
}

// Empty when the header is present, of this format and matches the payload; else why not.
std::string header_problem(const fs::path& file)
{
    std::ifstream in(file, std::ios::binary);
    std::string h(header_bytes, '\0');
    in.read(h.data(), static_cast<std::streamsize>(h.size()));
    if (h.rfind(header_magic, 0) != 0)
        return "no asphalt-dem checkpoint header (not a checkpoint, or one of format_version 1, before checksums)";
    std::map<std::string, std::string> field;
    std::istringstream lines(h.substr(0, h.find('\0')));
    for (std::string line; std::getline(lines, line);)
        if (const auto sp = line.find(' '); sp != std::string::npos) field[line.substr(0, sp)] = line.substr(sp + 1);
    if (field["format_version"] != std::to_string(checkpoint_format_version))
        return "format_version " + field["format_version"] + ", this build reads "
               + std::to_string(checkpoint_format_version);
    const auto [sum, bytes] = payload_checksum(file, header_bytes);
    if (field["payload_bytes"] != std::to_string(bytes) || field["fnv1a64"] != sum)
        return "damaged: its " + std::to_string(bytes) + " bytes do not match the checksum saved with them ("
               + field["payload_bytes"] + " bytes, fnv1a64 " + field["fnv1a64"] + "; now " + sum + ")";
    return {};
}

}  // namespace

void save_checkpoint(const World& w, const fs::path& path, const CheckpointInfo& info,
                     const std::function<void(std::int64_t)>& fill_run)
{
    const fs::path tmp = partial_path(path);
    run_files::writing(tmp, path);
    try {
        check_consistency<World>(w, path);
        std::error_code ec;
        fs::remove(tmp, ec);
        {
            h5::Id file = h5::create_file(tmp, header_bytes);
            write_world<World>(file.get(), w, info, fill_run);
            h5::close_file(file, tmp);
        }
        write_header(tmp);
        fs::rename(tmp, path);   // atomic on one file system: an old file stays until now
        run_files::done(tmp);
    } catch (const std::exception& e) {
        std::error_code ec;      // the file handle is closed by now (unwound)
        fs::remove(tmp, ec);
        run_files::done(tmp);
        throw CheckpointError("cannot save checkpoint " + path.string() + ": " + e.what());
    }
}

World load_checkpoint(const fs::path& path, CheckpointInfo* info)
{
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) bad(path, "", "no such file");
    const std::string problem = header_problem(path);
    if (!problem.empty() && problem.rfind("damaged", 0) != 0) bad(path, "", problem);
    World w;
    try {   // a damaged file is read too, so that an edited dataset is named; it is refused either way
        h5::Id file = h5::open_file_read_only(path);
        const Reader r{file.get(), path};
        w = read_world<World>(r, info);
        h5::close_file(file, path);
    } catch (const CheckpointError& e) {
        if (problem.empty()) throw;
        throw CheckpointError(std::string(e.what()) + "; " + problem);
    } catch (const std::exception& e) {
        bad(path, "", e.what() + (problem.empty() ? std::string() : "; " + problem));
    }
    if (!problem.empty()) bad(path, "", problem);
    return w;
}

}  // namespace adem
