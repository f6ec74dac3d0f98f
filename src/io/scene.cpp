// io/scene.cpp -- TOML -> validated Scene -> World. The only place where law
// names exist as text.
#include "io/scene.hpp"

#include "io/toml_reader.hpp"

#include "specimen/bonding.hpp"
#include "specimen/lattice.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>

namespace adem {

namespace {

// A list of ball pairs [[a, b], ...] with distinct ids in [0, n); nullopt (and a problem) when malformed.
std::optional<std::vector<std::pair<BallId, BallId>>> ball_pairs(TomlReader& r, const toml::table& t,
                                                             const std::string& path, const char* key,
                                                             std::int64_t n, const std::string& allowed)
{
    const toml::node* p = t.get(key);
    if (!p) return std::vector<std::pair<BallId, BallId>>{};
    std::vector<std::pair<BallId, BallId>> out;
    const toml::array* a = p->as_array();
    bool good = a != nullptr;
    for (std::size_t k = 0; good && k < a->size(); ++k) {
        const toml::array* pair = a->get(k)->as_array();
        good = pair && pair->size() == 2;
        if (!good) break;
        auto x = pair->get(0)->value<std::int64_t>(), y = pair->get(1)->value<std::int64_t>();
        good = x && y && *x >= 0 && *y >= 0 && *x < n && *y < n && *x != *y;
        if (good) out.emplace_back(static_cast<BallId>(*x), static_cast<BallId>(*y));
    }
    if (good) return out;
    r.problem(TomlReader::join(path, key), node_text(*p), allowed);
    return std::nullopt;
}

const auto positive = [](double v) { return v > 0.0 ? std::string() : std::string("must be > 0"); };
const auto non_negative = [](double v) { return v >= 0.0 ? std::string() : std::string("must be >= 0"); };

std::string index_path(const char* key, std::size_t i) { return std::string(key) + "[" + std::to_string(i) + "]"; }

// ---- [run] ---------------------------------------------------------------------------
struct RunInput {
    std::optional<double> dt, dt_safety, duration;
    std::optional<std::int64_t> steps;
};

RunInput read_run(TomlReader& r, const toml::table& root, Scene& s, bool lab)
{
    RunInput in;
    const toml::table* t = r.table(root, "", "run", !lab);
    if (!t) return in;
    r.known_keys(*t, "run", {"steps", "duration", "dt", "dt_safety", "seed", "local_damping", "gravity",
                             "allow_unstable_dt", "threads", "skin", "energy_check_every"});
    Settings& st = s.world.settings;
    in.steps = r.integer(*t, "run", "steps", false, 1);
    in.duration = r.number(*t, "run", "duration", false, "s", positive);
    in.dt = r.number(*t, "run", "dt", false, "s", positive);
    in.dt_safety = r.number(*t, "run", "dt_safety", false, "-", positive);
    if (lab) {   // the specimen's time step is known only once it is made; the [[test]]s set the length
        if (t->get("steps") || t->get("duration"))
            r.problem(t->get("steps") ? "run.steps" : "run.duration", "", "not used with [specimen]: each [[test]] sets its own length");
        if (t->get("dt")) r.problem("run.dt", "", "not used with [specimen]: give run.dt_safety (default 0.8)");
    } else {
        if (in.steps.has_value() == in.duration.has_value() && !t->get("steps") == !t->get("duration"))
            r.problem("run.steps", "", "give exactly one of run.steps and run.duration");
        if (!t->get("dt") == !t->get("dt_safety"))
            r.problem("run.dt", "", "give exactly one of run.dt [s] and run.dt_safety (fraction of the estimated limit)");
    }
    if (!lab) {   // the engine takes the time step from this rule when the run starts
        if (in.dt) st.dt_fixed = *in.dt;
        if (in.dt_safety) st.dt_safety = *in.dt_safety;
    }
    if (auto v = r.integer(*t, "run", "seed", false, 0)) s.seed = static_cast<std::uint64_t>(*v);
    if (auto v = r.number(*t, "run", "local_damping", false, "-", [](double a) {
            return a >= 0.0 && a < 1.0 ? std::string() : std::string("must be in [0, 1)");
        }))
        st.local_damping = *v;
    if (auto v = r.vector3(*t, "run", "gravity", false, "m/s^2")) st.gravity = *v;
    if (auto v = r.boolean(*t, "run", "allow_unstable_dt")) st.allow_unstable_dt = *v;
    if (auto v = r.integer(*t, "run", "threads", false, 1)) st.threads = static_cast<int>(*v);
    if (auto v = r.number(*t, "run", "skin", false, "m", positive)) st.skin = *v;
    if (auto v = r.integer(*t, "run", "energy_check_every", false, 0)) st.energy_check_every = static_cast<int>(*v);
    return in;
}

// ---- [materials.NAME] ------------------------------------------------------------------
std::map<std::string, int> read_materials(TomlReader& r, const toml::table& root, World& w)
{
    std::map<std::string, int> index;
    const toml::table* t = r.table(root, "", "materials", true);
    if (!t) return index;
    for (auto&& [k, v] : *t) {
        const std::string path = "materials." + std::string(k.str());
        const toml::table* m = v.as_table();
        if (!m) {
            r.problem(path, node_text(v), "must be a table [materials.NAME]");
            continue;
        }
        r.known_keys(*m, path, {"density", "contact_modulus", "stiffness_ratio", "friction"});
        Material mat;
        mat.name = std::string(k.str());
        mat.density = r.number(*m, path, "density", true, "kg/m^3", positive).value_or(0.0);
        mat.contact_modulus = r.number(*m, path, "contact_modulus", true, "Pa", positive).value_or(0.0);
        mat.stiffness_ratio = r.number(*m, path, "stiffness_ratio", true, "-", positive).value_or(0.0);
        mat.friction = r.number(*m, path, "friction", true, "-", non_negative).value_or(0.0);
        index[mat.name] = static_cast<int>(w.materials.size());
        w.materials.push_back(mat);
    }
    if (w.materials.empty()) r.problem("materials", "{}", "must name at least one material");
    return index;
}

std::optional<int> material_ref(TomlReader& r, const toml::table& t, const std::string& path,
                                const std::map<std::string, int>& materials)
{
    auto name = r.text(t, path, "material", true);
    if (!name) return std::nullopt;
    auto it = materials.find(*name);
    if (it != materials.end()) return it->second;
    std::string list;
    for (const auto& [k, v] : materials) list += (list.empty() ? "" : ", ") + k;
    r.problem(TomlReader::join(path, "material"), "\"" + *name + "\"", "unknown material; defined: " + list);
    return std::nullopt;
}

void add_ball(World& w, const Vec3& x, double radius, int material)
{
    w.balls.push_back(make_ball(x, radius, w.materials[material].density, material));
}

// ---- [[balls]] and [[generate]] ---------------------------------------------------------
void read_balls(TomlReader& r, const toml::table& root, World& w, const std::map<std::string, int>& materials)
{
    const auto balls = r.tables(root, "", "balls");
    for (std::size_t i = 0; i < balls.size(); ++i) {
        const toml::table& t = *balls[i];
        const std::string path = index_path("balls", i);
        r.known_keys(t, path, {"position", "radius", "material", "velocity", "spin", "fixed", "force", "moment"});
        auto x = r.vector3(t, path, "position", true, "m");
        auto radius = r.number(t, path, "radius", true, "m", positive);
        auto mat = material_ref(r, t, path, materials);
        if (!x || !radius || !mat) continue;
        add_ball(w, *x, *radius, *mat);
        Ball& b = w.balls.back();
        if (auto v = r.vector3(t, path, "velocity", false, "m/s")) b.velocity = *v;
        if (auto v = r.vector3(t, path, "spin", false, "rad/s")) b.spin = *v;
        if (auto v = r.boolean(t, path, "fixed")) b.fixed = *v;
        if (auto v = r.vector3(t, path, "force", false, "N")) b.applied_force = *v;
        if (auto v = r.vector3(t, path, "moment", false, "N m")) b.applied_moment = *v;
    }

    const auto gens = r.tables(root, "", "generate");
    for (std::size_t i = 0; i < gens.size(); ++i) {
        const toml::table& t = *gens[i];
        const std::string path = index_path("generate", i);
        auto kind = r.choice(t, path, "kind", true, {"hcp", "fcc", "chain"});
        if (!kind) continue;
        if (*kind == "hcp") {
            r.known_keys(t, path, {"kind", "material", "radius", "box_min", "box_max"});
            auto mat = material_ref(r, t, path, materials);
            auto radius = r.number(t, path, "radius", true, "m", positive);
            auto lo = r.vector3(t, path, "box_min", true, "m");
            auto hi = r.vector3(t, path, "box_max", true, "m");
            if (!mat || !radius || !lo || !hi) continue;
            if (((*hi - *lo).array() < 2.0 * *radius).any()) {
                r.problem(path + ".box_max", "", "box must be at least one diameter wide on every axis [m]");
                continue;
            }
            for (const Vec3& x : hcp_lattice(*radius, *lo, *hi)) add_ball(w, x, *radius, *mat);
        } else if (*kind == "fcc") {
            r.known_keys(t, path, {"kind", "material", "radius", "lattice_constant", "cells", "origin"});
            auto mat = material_ref(r, t, path, materials);
            auto radius = r.number(t, path, "radius", true, "m", positive);
            auto a = r.number(t, path, "lattice_constant", true, "m", positive);
            auto cells = r.vector3(t, path, "cells", true, "-");
            auto origin = r.vector3(t, path, "origin", false, "m");
            if (!mat || !radius || !a || !cells) continue;
            if ((cells->array() < 1.0).any() || (cells->array() != cells->array().round()).any()) {
                r.problem(path + ".cells", "", "must be three integers >= 1");
                continue;
            }
            const Eigen::Vector3i n = cells->cast<int>();
            for (const Vec3& x : fcc_lattice(*a, n, origin.value_or(Vec3::Zero()))) add_ball(w, x, *radius, *mat);
        } else {
            r.known_keys(t, path, {"kind", "material", "radius", "count", "origin"});
            auto mat = material_ref(r, t, path, materials);
            auto radius = r.number(t, path, "radius", true, "m", positive);
            auto count = r.integer(t, path, "count", true, 2);
            auto origin = r.vector3(t, path, "origin", false, "m");
            if (!mat || !radius || !count) continue;
            for (const Vec3& x : chain_positions(static_cast<int>(*count), *radius, origin.value_or(Vec3::Zero())))
                add_ball(w, x, *radius, *mat);
        }
    }
    if (w.balls.empty() && r.ok()) r.problem("balls", "", "the scene has no balls: add [[balls]] or [[generate]]");
}

// ---- [[boundary]]: prescribe motion or loads on a selection -------------------------------
// Returns each entry's selection (empty when the entry is in error), for [[schedule]].
std::vector<std::vector<BallId>> read_boundaries(TomlReader& r, const toml::table& root, World& w)
{
    std::vector<std::vector<BallId>> selections;
    const auto bounds = r.tables(root, "", "boundary");
    for (std::size_t i = 0; i < bounds.size(); ++i) {
        const toml::table& t = *bounds[i];
        const std::string path = index_path("boundary", i);
        r.known_keys(t, path, {"ids", "axis", "below", "above", "fixed", "velocity", "spin", "force", "moment"});
        std::vector<BallId>& chosen = selections.emplace_back();
        if (const toml::node* ids = t.get("ids")) {
            const toml::array* a = ids->as_array();
            bool good = a != nullptr;
            for (std::size_t k = 0; good && k < a->size(); ++k) {
                auto v = a->get(k)->value<std::int64_t>();
                good = v && *v >= 0 && *v < static_cast<std::int64_t>(w.balls.size());
                if (good) chosen.push_back(static_cast<BallId>(*v));
            }
            if (!good) {
                r.problem(path + ".ids", node_text(*ids),
                          "must be ball ids in [0, " + std::to_string(w.balls.size()) + ")");
                chosen.clear();
                continue;
            }
        } else {
            auto axis = r.choice(t, path, "axis", true, {"x", "y", "z"});
            auto below = r.number(t, path, "below", false, "m");
            auto above = r.number(t, path, "above", false, "m");
            if (!below && !above && !t.get("below") && !t.get("above"))
                r.problem(path + ".below", "", "give ids, or axis with below and/or above [m]");
            if (!axis) continue;
            const int d = (*axis)[0] - 'x';
            // Positions relative to the extent of the generated balls, so "the bottom layer"
            // is `below = 0.5 * R` whatever the origin.
            double lo = std::numeric_limits<double>::infinity(), hi = -lo;
            for (const Ball& b : w.balls) {
                lo = std::min(lo, b.position[d]);
                hi = std::max(hi, b.position[d]);
            }
            for (BallId k = 0; k < static_cast<BallId>(w.balls.size()); ++k) {
                const double x = w.balls[k].position[d];
                const bool in = (below && x < lo + *below) || (above && x > hi - *above);
                if (in) chosen.push_back(k);
            }
            if (chosen.empty() && r.ok())
                r.problem(path, "", "selects no ball (below/above are measured from the lowest/highest centre)");
        }
        auto fixed = r.boolean(t, path, "fixed");
        auto v = r.vector3(t, path, "velocity", false, "m/s");
        auto spin = r.vector3(t, path, "spin", false, "rad/s");
        auto f = r.vector3(t, path, "force", false, "N");
        auto m = r.vector3(t, path, "moment", false, "N m");
        for (BallId k : chosen) {
            Ball& b = w.balls[k];
            if (fixed) b.fixed = *fixed;
            if (v) b.velocity = *v;
            if (spin) b.spin = *spin;
            if (f) b.applied_force = *f;
            if (m) b.applied_moment = *m;
        }
    }
    return selections;
}

// ---- [[walls]] ---------------------------------------------------------------------------
void read_walls(TomlReader& r, const toml::table& root, World& w)
{
    const auto walls = r.tables(root, "", "walls");
    std::set<std::string> names;
    for (std::size_t i = 0; i < walls.size(); ++i) {
        const toml::table& t = *walls[i];
        const std::string path = index_path("walls", i);
        auto kind = r.choice(t, path, "kind", true, {"plane", "cylinder"});
        if (!kind) continue;
        Wall wall;
        wall.name = r.text(t, path, "name", false).value_or("wall" + std::to_string(i));
        if (!names.insert(wall.name).second) r.problem(path + ".name", "\"" + wall.name + "\"", "must be unique");
        if (wall.name.empty() || wall.name.find_first_of("/,\" []") != std::string::npos)
            r.problem(path + ".name", "\"" + wall.name + "\"", "must be non-empty without '/', ',', '\"', '[', ']' or spaces");
        if (*kind == "plane") {
            r.known_keys(t, path, {"kind", "name", "point", "normal", "velocity", "stiffness_n", "stiffness_s", "friction"});
            wall.kind = Wall::Kind::plane;
            auto p = r.vector3(t, path, "point", true, "m");
            auto n = r.vector3(t, path, "normal", true, "-");
            if (p) wall.point = *p;
            if (n) {
                if (n->norm() == 0.0) r.problem(path + ".normal", "[0, 0, 0]", "must be a non-zero vector (towards the balls)");
                else wall.direction = n->normalized();
            }
        } else {
            r.known_keys(t, path, {"kind", "name", "point", "axis", "radius", "velocity", "stiffness_n", "stiffness_s", "friction"});
            wall.kind = Wall::Kind::cylinder;
            auto p = r.vector3(t, path, "point", true, "m");
            auto a = r.vector3(t, path, "axis", true, "-");
            if (p) wall.point = *p;
            if (a) {
                if (a->norm() == 0.0) r.problem(path + ".axis", "[0, 0, 0]", "must be a non-zero vector");
                else wall.direction = a->normalized();
            }
            wall.radius = r.number(t, path, "radius", true, "m", positive).value_or(0.0);
        }
        if (auto v = r.vector3(t, path, "velocity", false, "m/s")) wall.velocity = *v;
        // A wall's springs: a number [N/m] or absent (rigid, theory.md §1.1).
        if (auto k = r.number(t, path, "stiffness_n", false, "N/m", positive)) wall.k_n = *k;
        if (auto k = r.number(t, path, "stiffness_s", false, "N/m", positive)) wall.k_s = *k;
        wall.friction = r.number(t, path, "friction", true, "-", non_negative).value_or(0.0);
        w.walls.push_back(wall);
    }
}

// ---- [contacts] and [bonds] -----------------------------------------------------------------
std::optional<StrengthDistribution> read_strength(TomlReader& r, const toml::table& parent, const std::string& parent_path,
                                                  const char* key)
{
    const toml::table* t = r.table(parent, parent_path, key, true);
    if (!t) return std::nullopt;
    const std::string path = TomlReader::join(parent_path, key);
    StrengthDistribution d;
    auto kind = r.choice(*t, path, "distribution", true, {"constant", "normal", "weibull"});
    if (!kind) return std::nullopt;
    if (*kind == "constant") {
        r.known_keys(*t, path, {"distribution", "value"});
        d.kind = StrengthDistribution::Kind::constant;
        d.value = r.number(*t, path, "value", true, "Pa", positive).value_or(0.0);
    } else if (*kind == "normal") {
        r.known_keys(*t, path, {"distribution", "mean", "std"});
        d.kind = StrengthDistribution::Kind::normal;
        d.mean = r.number(*t, path, "mean", true, "Pa", positive).value_or(0.0);
        d.std = r.number(*t, path, "std", true, "Pa", positive).value_or(0.0);
    } else {
        r.known_keys(*t, path, {"distribution", "shape", "scale"});
        d.kind = StrengthDistribution::Kind::weibull;
        d.shape = r.number(*t, path, "shape", true, "-", positive).value_or(0.0);
        d.scale = r.number(*t, path, "scale", true, "Pa", positive).value_or(0.0);
    }
    return d;
}

void read_laws(TomlReader& r, const toml::table& root, Scene& s)
{
    World& w = s.world;
    if (const toml::table* t = r.table(root, "", "contacts", true)) {
        r.known_keys(*t, "contacts", {"ball_ball", "ball_wall", "burgers"});
        if (auto v = r.choice(*t, "contacts", "ball_ball", true, {"linear", "burgers", "none"}))
            w.ball_ball_law = *v == "linear" ? BallBallLaw::linear : *v == "burgers" ? BallBallLaw::burgers : BallBallLaw::none;
        const bool burgers = w.ball_ball_law == BallBallLaw::burgers;
        if (const toml::table* b = r.table(*t, "contacts", "burgers", burgers)) {
            // Per-contact constants of the point contact's normal channel (theory.md §5, §6.2).
            const std::string path = "contacts.burgers";
            r.known_keys(*b, path, {"k_maxwell", "c_maxwell", "k_kelvin", "c_kelvin", "shear_ratio"});
            if (!burgers && r.ok())
                r.problem(path, "", "is used only with contacts.ball_ball = \"burgers\"");
            BurgersContactSpec& c = w.burgers_contact;
            c.normal.k_maxwell = r.number(*b, path, "k_maxwell", true, "N/m", positive).value_or(0.0);
            c.normal.c_maxwell = r.number(*b, path, "c_maxwell", true, "N s/m", positive).value_or(0.0);
            c.normal.k_kelvin = r.number(*b, path, "k_kelvin", true, "N/m", positive).value_or(0.0);
            c.normal.c_kelvin = r.number(*b, path, "c_kelvin", true, "N s/m", positive).value_or(0.0);
            c.shear_ratio = r.number(*b, path, "shear_ratio", true, "-", positive).value_or(0.0);
        }
        if (auto v = r.choice(*t, "contacts", "ball_wall", false, {"linear", "none"})) w.ball_wall_law = *v == "linear";
        else if (!t->get("ball_wall")) w.ball_wall_law = !w.walls.empty();
    }
    const toml::table* t = r.table(root, "", "bonds", false);
    if (!t) return;
    auto law = r.choice(*t, "bonds", "law", true, {"parallel_bond", "burgers_bond", "none"});
    if (!law || *law == "none") return;
    BondSpec spec;
    spec.seed = s.seed;
    if (*law == "parallel_bond") {
        r.known_keys(*t, "bonds", {"law", "modulus", "stiffness_ratio", "radius_multiplier", "gap_tolerance", "pairs",
                                   "tensile_strength", "shear_strength"});
        spec.law = BondSpec::Law::parallel_bond;
        spec.modulus = r.number(*t, "bonds", "modulus", true, "Pa", positive).value_or(0.0);
    } else {
        r.known_keys(*t, "bonds", {"law", "maxwell_modulus", "maxwell_viscosity", "kelvin_modulus", "kelvin_viscosity",
                                   "stiffness_ratio", "radius_multiplier", "gap_tolerance", "pairs", "tensile_strength",
                                   "shear_strength"});
        spec.law = BondSpec::Law::burgers_bond;   // theory.md §6: mastic moduli -> per-area fibres
        spec.burgers.maxwell_modulus = r.number(*t, "bonds", "maxwell_modulus", true, "Pa", positive).value_or(0.0);
        spec.burgers.maxwell_viscosity = r.number(*t, "bonds", "maxwell_viscosity", true, "Pa s", positive).value_or(0.0);
        spec.burgers.kelvin_modulus = r.number(*t, "bonds", "kelvin_modulus", true, "Pa", positive).value_or(0.0);
        spec.burgers.kelvin_viscosity = r.number(*t, "bonds", "kelvin_viscosity", true, "Pa s", positive).value_or(0.0);
    }
    spec.stiffness_ratio = r.number(*t, "bonds", "stiffness_ratio", true, "-", positive).value_or(0.0);
    spec.radius_multiplier = r.number(*t, "bonds", "radius_multiplier", true, "-", [](double l) {
        return l > 0.0 && l <= 1.0 ? std::string() : std::string("must be in (0, 1]");
    }).value_or(0.0);
    auto tensile = read_strength(r, *t, "bonds", "tensile_strength");
    auto shear = read_strength(r, *t, "bonds", "shear_strength");
    auto gap = r.number(*t, "bonds", "gap_tolerance", false, "m", non_negative);
    const auto n_balls = static_cast<std::int64_t>(w.balls.size());
    const auto pairs = ball_pairs(r, *t, "bonds", "pairs", n_balls,
                                    "must be [[a, b], ...] with distinct ball ids in [0, " + std::to_string(n_balls) + ")")
                           .value_or(std::vector<std::pair<BallId, BallId>>{});
    if (!gap && !t->get("pairs") && !t->get("gap_tolerance"))
        r.problem("bonds.gap_tolerance", "", "give bonds.gap_tolerance [m] (bond every pair closer) and/or bonds.pairs");
    if (!r.ok() || !tensile || !shear) return;
    spec.tensile = *tensile;
    spec.shear = *shear;
    if (s.specimen) {   // bonded after packing (specimen/preparation.hpp): by gap only
        if (t->get("pairs")) r.problem("bonds.pairs", "", "not used with [specimen]: the balls are made at run time; give bonds.gap_tolerance [m]");
        if (!gap) r.problem("bonds.gap_tolerance", "", "required with [specimen] [m]");
        s.specimen->bonds = spec;
        s.specimen->gap_tolerance = gap.value_or(0.0);
        return;
    }
    s.bonds = spec;
    if (!pairs.empty()) bond_pairs(w, spec, pairs);
    if (gap) bond_close_pairs(w, spec, *gap);
}

// ---- [output] ---------------------------------------------------------------------------
void read_output(TomlReader& r, const toml::table& root, Scene& s)
{
    const toml::table* t = r.table(root, "", "output", false);
    s.output.stem = s.name;
    if (!t) return;
    r.known_keys(*t, "output",
                 {"directory", "stem", "history_every", "snapshot_every", "track_balls", "track_bonds"});
    if (auto v = r.text(*t, "output", "directory", false)) s.output.directory = *v;
    if (auto v = r.text(*t, "output", "stem", false)) s.output.stem = *v;
    if (auto v = r.integer(*t, "output", "history_every", false, 1)) s.output.history_every = static_cast<int>(*v);
    if (auto v = r.integer(*t, "output", "snapshot_every", false, 0)) s.output.snapshot_every = static_cast<int>(*v);
    if (s.specimen) {
        for (const char* key : {"history_every", "track_balls", "track_bonds"})
            if (t->get(key))
                r.problem(std::string("output.") + key, "", "not used with [specimen] (each [[test]] has record_every)");
        return;
    }
    const auto n = static_cast<std::int64_t>(s.world.balls.size());
    if (const toml::node* p = t->get("track_balls")) {
        const toml::array* a = p->as_array();
        bool good = a != nullptr;
        for (std::size_t k = 0; good && k < a->size(); ++k) {
            auto id = a->get(k)->value<std::int64_t>();
            good = id && *id >= 0 && *id < n;
            if (good) s.output.track_balls.push_back(static_cast<BallId>(*id));
        }
        if (!good) r.problem("output.track_balls", node_text(*p), "must be ball ids in [0, " + std::to_string(n) + ")");
    }
    const auto is_bond = [&](BallId a, BallId b) {
        const auto same = [&](const auto& bond) { return bond.a == a && bond.b == b; };
        return std::any_of(s.world.bonds.begin(), s.world.bonds.end(), same)
            || std::any_of(s.world.burgers_bonds.begin(), s.world.burgers_bonds.end(), same);
    };
    const std::string not_bonds = "must be [[a, b], ...] naming bonds the scene creates";
    if (auto pairs = ball_pairs(r, *t, "output", "track_bonds", n, not_bonds)) {
        for (auto [x, y] : *pairs) {
            const BallId a = std::min(x, y), b = std::max(x, y);
            if (!is_bond(a, b)) {
                r.problem("output.track_bonds", node_text(*t->get("track_bonds")), not_bonds);
                break;
            }
            s.output.track_bonds.emplace_back(a, b);
        }
    }
}

// ---- [[schedule]]: timed changes (engine/schedule.hpp) ------------------------------------
void read_schedule(TomlReader& r, const toml::table& root, Scene& s,
                   const std::vector<std::vector<BallId>>& boundaries)
{
    const auto entries = r.tables(root, "", "schedule");
    const World& w = s.world;
    for (std::size_t i = 0; i < entries.size(); ++i) {
        const toml::table& t = *entries[i];
        const std::string path = index_path("schedule", i);
        r.known_keys(t, path, {"at", "boundary", "wall", "velocity", "spin", "force", "moment"});
        ScheduledChange c;
        auto at = r.number(t, path, "at", true, "s", non_negative);
        c.velocity = r.vector3(t, path, "velocity", false, "m/s");
        c.spin = r.vector3(t, path, "spin", false, "rad/s");
        c.force = r.vector3(t, path, "force", false, "N");
        c.moment = r.vector3(t, path, "moment", false, "N m");
        if (!t.get("velocity") && !t.get("spin") && !t.get("force") && !t.get("moment"))
            r.problem(path, "", "give at least one of velocity [m/s], spin [rad/s], force [N], moment [N m]");
        const bool by_boundary = t.get("boundary") != nullptr, by_wall = t.get("wall") != nullptr;
        if (by_boundary == by_wall) {
            r.problem(path + ".boundary", "",
                      "give exactly one of boundary (index of a [[boundary]] entry) and wall (index of a [[walls]] entry)");
            continue;
        }
        if (by_boundary) {
            const auto n = static_cast<std::int64_t>(boundaries.size());
            auto k = r.integer(t, path, "boundary", true, 0);
            if (k && *k >= n) {
                r.problem(path + ".boundary", std::to_string(*k),
                          n == 0 ? "the scene has no [[boundary]] entry"
                                 : "must be the index of a [[boundary]] entry, in [0, " + std::to_string(n) + ")");
                k.reset();
            }
            if (!k) continue;
            c.balls = boundaries[*k];
            if (c.velocity || c.spin)
                for (BallId id : c.balls)
                    if (!w.balls[id].fixed) {
                        r.problem(path + (c.velocity ? ".velocity" : ".spin"), node_text(*t.get(c.velocity ? "velocity" : "spin")),
                                  "velocity and spin act on prescribed balls only: ball " + std::to_string(id)
                                      + " of boundary[" + std::to_string(*k) + "] is free (set fixed = true)");
                        break;
                    }
        } else {
            const auto n = static_cast<std::int64_t>(w.walls.size());
            auto k = r.integer(t, path, "wall", true, 0);
            if (k && *k >= n) {
                r.problem(path + ".wall", std::to_string(*k),
                          n == 0 ? "the scene has no [[walls]] entry"
                                 : "must be the index of a [[walls]] entry, in [0, " + std::to_string(n) + ")");
                k.reset();
            }
            if (!k) continue;
            c.wall = static_cast<int>(*k);
            for (const char* key : {"spin", "force", "moment"})
                if (const toml::node* v = t.get(key))
                    r.problem(path + "." + key, node_text(*v), "a wall takes velocity only [m/s]");
        }
        if (!at) continue;
        c.time = *at;
        c.entry = i;
        s.schedule.changes.push_back(c);
    }
    // Applied in time order; equal times in file order.
    std::stable_sort(s.schedule.changes.begin(), s.schedule.changes.end(),
                     [](const ScheduledChange& x, const ScheduledChange& y) { return x.time < y.time; });
}

// ---- [specimen] and [[test]] (specimen/preparation.hpp, lab/lab_tests.hpp) ------------------------
void read_specimen(TomlReader& r, const toml::table& root, Scene& s, const std::map<std::string, int>& materials,
                   const std::optional<double>& dt_safety, const std::string& fingerprint)
{
    const toml::table* t = r.table(root, "", "specimen", true);
    if (!t) return;
    r.known_keys(*t, "specimen", {"material", "diameter", "height", "solid_fraction", "seed", "equilibrium_ratio",
                                  "settle_ratio", "seating_stress", "remove_mould", "wall_friction", "friction_during_packing",
                                  "file", "grading", "clumps"});
    SpecimenSpec& sp = *s.specimen;
    PackingSpec& p = sp.packing;
    if (auto m = material_ref(r, *t, "specimen", materials)) p.material = s.world.materials[*m];
    p.mould_diameter_m = r.number(*t, "specimen", "diameter", true, "m", positive).value_or(0.0);
    p.mould_height_m = r.number(*t, "specimen", "height", true, "m", positive).value_or(0.0);
    p.solid_fraction = r.number(*t, "specimen", "solid_fraction", true, "-", positive).value_or(0.0);
    p.seed = static_cast<std::uint64_t>(r.integer(*t, "specimen", "seed", false, 0).value_or(static_cast<std::int64_t>(s.seed)));
    if (auto v = r.number(*t, "specimen", "equilibrium_ratio", false, "-", positive)) p.equilibrium_ratio = *v;
    if (auto v = r.number(*t, "specimen", "settle_ratio", false, "-", positive)) sp.settle_ratio = *v;
    if (auto v = r.boolean(*t, "specimen", "remove_mould")) sp.remove_mould = *v;
    if (auto v = r.number(*t, "specimen", "seating_stress", false, "Pa", positive)) sp.seating_stress = *v;
    if (auto v = r.number(*t, "specimen", "wall_friction", false, "-", non_negative)) p.wall_friction = *v;
    if (auto v = r.number(*t, "specimen", "friction_during_packing", false, "-", non_negative)) p.friction_during_packing = *v;
    if (auto v = r.text(*t, "specimen", "file", false)) s.specimen_file = *v;
    if (const toml::table* c = r.table(*t, "specimen", "clumps", false)) {   // two-ball clumps (specimen/preparation.hpp)
        r.known_keys(*c, "specimen.clumps", {"fraction", "aspect_ratio"});
        sp.clump_fraction = r.number(*c, "specimen.clumps", "fraction", true, "-", [](double f) {
            return f >= 0.0 && f <= 1.0 ? std::string() : std::string("must be in [0, 1]");
        }).value_or(0.0);
        sp.clump_aspect_ratio = r.number(*c, "specimen.clumps", "aspect_ratio", true, "-", [](double a) {
            return a >= 1.0 && a <= 3.0 ? std::string() : std::string("must be in [1, 3] (length / width)");
        }).value_or(1.0);
    }
    if (dt_safety) sp.dt_safety = *dt_safety;
    p.dt_safety = std::min(p.dt_safety, sp.dt_safety);
    p.local_damping = std::max(p.local_damping, s.world.settings.local_damping);
    if (const toml::table* g = r.table(*t, "specimen", "grading", true)) {
        const std::string path = "specimen.grading";
        r.known_keys(*g, path, {"sieve", "passing", "cutoff", "source"});
        p.grading.sieve_m = r.numbers(*g, path, "sieve", true, "m").value_or(std::vector<double>{});
        p.grading.passing = r.numbers(*g, path, "passing", true, "%").value_or(std::vector<double>{});
        p.grading.cutoff_m = r.number(*g, path, "cutoff", true, "m", positive).value_or(0.0);
        r.text(*g, path, "source", false);
        if (p.grading.sieve_m.size() != p.grading.passing.size() && r.ok())
            r.problem(path + ".passing", std::to_string(p.grading.passing.size()) + " values",
                      "must have one value per sieve (" + std::to_string(p.grading.sieve_m.size()) + ")");
    }
    if (r.ok())
        for (const Problem& q : check(p, "specimen")) {
            // check() names PackingSpec fields; map them to the scene's keys
            std::string field = q.field;
            for (auto [from, to] : {std::pair{"mould_diameter_m", "diameter"}, std::pair{"mould_height_m", "height"},
                                    std::pair{"grading.sieve_m", "grading.sieve"}, std::pair{"grading.cutoff_m", "grading.cutoff"}})
                if (auto at = field.find(from); at != std::string::npos) field.replace(at, std::string(from).size(), to);
            r.problem(field, q.value, q.allowed);
        }
    s.specimen_fingerprint = fingerprint;
}

void read_tests(TomlReader& r, const toml::table& root, Scene& s)
{
    const auto tests = r.tables(root, "", "test");
    if (tests.empty()) r.problem("test", "", "missing; a [specimen] scene needs at least one [[test]] (kind = \"uniaxial\" | \"creep\" | \"none\")");
    std::set<std::string> names;
    for (std::size_t i = 0; i < tests.size(); ++i) {
        const toml::table& t = *tests[i];
        const std::string path = index_path("test", i);
        auto kind = r.choice(t, path, "kind", true, {"uniaxial", "creep", "none"});
        if (!kind) continue;
        LabTest test;
        test.name = r.text(t, path, "name", false).value_or(*kind);
        if (!names.insert(test.name).second) r.problem(path + ".name", "\"" + test.name + "\"", "must be unique among the tests");
        if (*kind == "uniaxial") {
            r.known_keys(t, path, {"kind", "name", "strain_rate", "target_strain", "unload", "record_every", "fit_fraction"});
            test.kind = LabTest::Kind::uniaxial;
            UniaxialSpec& u = test.uniaxial;
            u.strain_rate = r.number(t, path, "strain_rate", true, "1/s", positive).value_or(0.0);
            u.target_strain = r.number(t, path, "target_strain", true, "-", [](double e) {
                return e > 0.0 && e < 0.5 ? std::string() : std::string("must be in (0, 0.5)");
            }).value_or(0.0);
            if (auto v = r.boolean(t, path, "unload")) u.unload = *v;
            if (auto v = r.integer(t, path, "record_every", false, 1)) u.record_every = static_cast<int>(*v);
            if (auto v = r.number(t, path, "fit_fraction", false, "-", [](double f) {
                    return f > 0.0 && f <= 1.0 ? std::string() : std::string("must be in (0, 1]");
                }))
                u.fit_fraction = *v;
        } else if (*kind == "creep") {
            r.known_keys(t, path, {"kind", "name", "stress", "ramp_time", "duration", "gain", "max_speed", "record_every"});
            test.kind = LabTest::Kind::creep;
            CreepSpec& c = test.creep;
            c.stress = r.number(t, path, "stress", true, "Pa", positive).value_or(0.0);
            c.ramp_time = r.number(t, path, "ramp_time", true, "s", positive).value_or(0.0);
            c.duration = r.number(t, path, "duration", true, "s", positive).value_or(0.0);
            if (auto v = r.number(t, path, "gain", false, "-", [](double a) {
                    return a > 0.0 && a < 1.0 ? std::string() : std::string("must be in (0, 1): the servo is stable below 1");
                }))
                c.gain = *v;
            if (auto v = r.number(t, path, "max_speed", false, "m/s", positive)) c.max_speed = *v;
            if (auto v = r.integer(t, path, "record_every", false, 1)) c.record_every = static_cast<int>(*v);
        } else {
            r.known_keys(t, path, {"kind", "name"});
            test.kind = LabTest::Kind::none;
        }
        s.tests.push_back(test);
    }
}

// The tables that make a specimen, as text: a saved specimen is reused only by a scene
// whose fingerprint is the same.
std::string specimen_fingerprint(const toml::table& root)
{
    std::ostringstream out;
    for (const char* key : {"specimen", "materials", "contacts", "bonds"})
        if (const toml::node* n = root.get(key)) {
            toml::table one;
            one.insert(key, *n);
            if (auto* sp = one.get(key)->as_table(); sp && std::string(key) == "specimen") sp->erase("file");
            out << one << '\n';
        }
    if (const toml::node* run = root.get("run"))
        if (const toml::table* t = run->as_table())
            for (const char* key : {"seed", "dt_safety", "local_damping"})
                if (const toml::node* n = t->get(key)) out << "run." << key << " = " << node_text(*n) << '\n';
    return out.str();
}

}  // namespace

Scene parse_scene(const std::string& text, const std::string& path)
{
    Scene s;
    s.path = path;
    s.text = text;
    const toml::table root = parse_toml(text, path);
    TomlReader r(path);
    r.known_keys(root, "", {"scene", "run", "materials", "balls", "generate", "boundary", "walls", "contacts",
                            "bonds", "output", "schedule", "specimen", "test"});
    const bool lab = root.get("specimen") != nullptr;   // a graded specimen made at run time, then [[test]]s
    if (lab) {
        s.specimen.emplace();
        for (const char* key : {"balls", "generate", "boundary", "walls", "schedule"})
            if (root.get(key))
                r.problem(key, "", "not used with [specimen]: the specimen, its mould and platens are made at run time");
    } else if (root.get("test")) {
        r.problem("test", "", "needs a [specimen] table (the [[test]]s run on a prepared specimen)");
    }
    if (const toml::table* t = r.table(root, "", "scene", true)) {
        r.known_keys(*t, "scene", {"name", "description", "time_scale"});
        s.name = r.text(*t, "scene", "name", true).value_or("");
        s.description = r.text(*t, "scene", "description", false).value_or("");
        s.time_scale = r.number(*t, "scene", "time_scale", false, "-", positive).value_or(1.0);
        if (s.name.empty() && t->get("name")) r.problem("scene.name", "\"\"", "must not be empty");
        if (s.name.find('/') != std::string::npos) r.problem("scene.name", "\"" + s.name + "\"", "must not contain '/'");
    }
    const RunInput run = read_run(r, root, s, lab);
    const auto materials = read_materials(r, root, s.world);
    if (lab) {
        if (r.ok()) read_specimen(r, root, s, materials, run.dt_safety, specimen_fingerprint(root));
        if (r.ok()) read_laws(r, root, s);
        if (r.ok()) read_output(r, root, s);
        read_tests(r, root, s);
        r.finish();
        s.key_units = r.units();
        s.world.ball_wall_law = true;   // platens (and the mould while packing)
        if (s.specimen) {
            s.specimen->contact_law = s.world.ball_ball_law;
            s.specimen->burgers_contact = s.world.burgers_contact;
        }
        return s;
    }
    if (r.ok()) read_balls(r, root, s.world, materials);
    std::vector<std::vector<BallId>> boundaries;
    if (r.ok()) boundaries = read_boundaries(r, root, s.world);
    read_walls(r, root, s.world);
    if (r.ok()) read_laws(r, root, s);
    if (r.ok()) read_output(r, root, s);
    if (r.ok()) read_schedule(r, root, s, boundaries);
    r.finish();
    s.key_units = r.units();

    s.steps = run.steps.value_or(0);   // from run.duration once the time step is known (drivers/run.hpp)
    s.duration = run.duration;
    return s;
}

Scene read_scene(const std::string& path) { return parse_scene(read_input_file(path), path); }

}  // namespace adem

namespace adem {

std::string scene_reference()
{
    return R"(Scene file reference (TOML). SI units. Unknown keys are errors.

[scene]            name (string, required: output file stem), description, time_scale [-] (default 1:
                   simulated times are laboratory times x time_scale, viscosities scaled alike; figures
                   state the laboratory equivalent)
[run]              steps (int >= 1) | duration [s]     -- exactly one
                   dt [s] | dt_safety [-]              -- exactly one; dt_safety x estimated limit (theory.md §7.3)
                   seed (int, strength draws), local_damping alpha_d in [0, 1) (default 0),
                   gravity [m/s^2] (default [0, 0, 0]), allow_unstable_dt (default false: refuse dt above
                   the estimated limit), threads (default 1; results do not depend on it), skin [m]
                   (neighbour list; default 0.1 x smallest radius), energy_check_every (steps, default 100;
                   0 = off; a run stops when E_kin + E_stored exceeds 1e4 x (initial energy + all work done))
[materials.NAME]   density [kg/m^3], contact_modulus E_c [Pa] (k_n = 4 R E_c, seed Eq. 1),
                   stiffness_ratio n = k_n/k_s [-] (seed Eq. 3), friction f [-]
[[balls]]          position [m], radius [m], material, velocity [m/s], spin [rad/s], fixed (motion
                   prescribed), force [N], moment [N m] (constant applied loads)
[[generate]]       kind = "hcp": material, radius, box_min, box_max [m] (touching, inside the box)
                   kind = "fcc": material, radius, lattice_constant [m], cells [nx, ny, nz], origin [m]
                   kind = "chain": material, radius, count (>= 2), origin [m] (touching, along +x)
                   Balls are numbered in the order they are listed and generated, [[balls]] first.
[[boundary]]       ids = [..] | axis = "x"|"y"|"z" with below / above [m] measured from the lowest /
                   highest centre; sets fixed, velocity, spin, force, moment on the selection
[[walls]]          kind = "plane": name, point [m], normal (towards the balls), velocity [m/s],
                   stiffness_n, stiffness_s [N/m] (absent = rigid), friction f_w
                   kind = "cylinder": name, point, axis, radius [m] (balls inside), velocity,
                   stiffness_n, stiffness_s, friction
[[schedule]]       timed changes: at [s] (>= 0; applies at the first step boundary t^n >= at, between
                   steps), boundary = i (the balls [[boundary]] entry i selects) | wall = i ([[walls]]
                   entry i) -- exactly one; velocity [m/s], spin [rad/s] (prescribed balls; walls:
                   velocity only), force [N], moment [N m] (applied loads of any ball). Entries are
                   sorted by at (equal times keep file order).
[contacts]         ball_ball = "linear" | "burgers" | "none"; ball_wall = "linear" | "none" (default
                   linear when there are walls). "none" switches detection off: no cost.
[contacts.burgers] Burger's point contact (theory.md §5; required with ball_ball = "burgers"):
                   per-contact normal channel k_maxwell K_m [N/m], c_maxwell C_m [N s/m], k_kelvin K_k
                   [N/m], c_kelvin C_k [N s/m]; shear_ratio n_b [-] (shear constants = normal / n_b);
                   friction = min of the two balls' f. Active while the balls overlap, no tension.
[bonds]            law = "parallel_bond" | "burgers_bond" | "none"
                   parallel_bond: modulus E_bar [Pa] (seed Eq. 2), stiffness_ratio n_bar [-] (seed Eq. 4)
                   burgers_bond (theory.md §6): the mastic's maxwell_modulus E1 [Pa], maxwell_viscosity
                   eta1 [Pa s], kelvin_modulus E2 [Pa], kelvin_viscosity eta2 [Pa s] (per-area fibres
                   k = E/(R_a+R_b), c = eta/(R_a+R_b)); stiffness_ratio n_b [-] for springs and dashpots
                   both: radius_multiplier lambda in (0, 1] (R_bar = lambda min(R_a, R_b), seed Eq. 5),
                   gap_tolerance [m] (bond every pair with gap <= it) and/or pairs = [[a, b], ...],
                   tensile_strength, shear_strength = { distribution = "constant", value [Pa] }
                                                    | { distribution = "normal", mean [Pa], std [Pa] }
                                                    | { distribution = "weibull", shape [-], scale [Pa] }
[specimen]         a graded specimen made at run time (specimen/preparation.hpp; no [[balls]], [[generate]],
                   [[walls]], [[boundary]], [[schedule]]): material, diameter, height [m] of the mould,
                   solid_fraction (modelled particles / mould volume, <= 0.70), seed (default run.seed),
                   equilibrium_ratio (packing, default 1e-3), seating_stress [Pa] (platen stress the
                   bonds are made at, default 1e4), settle_ratio (default 1e-3), remove_mould (default
                   true), wall_friction, friction_during_packing, file (where the prepared specimen is
                   saved and reused; default DIR/STEM_specimen.h5), clumps = { fraction, aspect_ratio }
                   (that share of the spheres replaced by two-ball clumps of the same volume, length /
                   width in [1, 3]). [bonds] then needs gap_tolerance [m].
[specimen.grading] sieve [m] (list), passing [%] (one per sieve, 100 at the largest), cutoff [m]
                   (finer particles are mastic), source (citation text)
[[test]]           kind = "uniaxial": strain_rate [1/s], target_strain [-], unload (default true),
                   record_every (steps), fit_fraction (E, nu fit window, default 0.4)
                   kind = "creep": stress [Pa], ramp_time [s], duration [s], gain (servo, in (0, 1),
                   default 0.5), max_speed [m/s], record_every
                   kind = "none": prepare the specimen only. name (default the kind) sets the file stem.
[output]           directory (default "out"), stem (default scene.name), history_every (steps, default 1),
                   snapshot_every (steps; 0 = first and last only), track_balls = [ids],
                   track_bonds = [[a, b], ...]
)";
}

}  // namespace adem
