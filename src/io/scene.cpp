// io/scene.cpp -- TOML -> validated Scene -> World. The only place where law
// names exist as text.
#include "io/scene.hpp"

#include "io/checkpoint.hpp"
#include "io/toml_reader.hpp"

#include "lab/gauges.hpp"

#include "specimen/bonding.hpp"
#include "specimen/grading.hpp"
#include "specimen/lattice.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <numbers>
#include <set>
#include <sstream>

namespace adem {

const std::vector<SceneTable>& scene_schema()
{
    static const std::vector<SceneTable> schema = {
        {"", {"scene", "run", "materials", "balls", "generate", "boundary", "walls", "contacts", "bonds", "output",
              "schedule", "specimen", "test", "start", "servo"}},
        {"scene", {"name", "description", "time_scale"}},
        {"run", {"steps", "duration", "dt", "dt_safety", "seed", "local_damping", "gravity", "allow_unstable_dt",
                 "threads", "skin", "energy_check_every", "allow_initial_overlap"}},
        {"materials.NAME", {"density", "contact_modulus", "stiffness_ratio", "friction"}},
        {"balls[]", {"position", "radius", "material", "velocity", "spin", "fixed", "force", "moment"}},
        {"generate[] kind=hcp", {"kind", "material", "radius", "box_min", "box_max"}},
        {"generate[] kind=fcc", {"kind", "material", "radius", "lattice_constant", "cells", "origin"}},
        {"generate[] kind=chain", {"kind", "material", "radius", "count", "origin"}},
        {"boundary[]", {"ids", "axis", "below", "above", "fixed", "velocity", "spin", "force", "moment"}},
        {"walls[] kind=plane", {"kind", "name", "point", "normal", "velocity", "stiffness_n", "stiffness_s", "friction"}},
        {"walls[] kind=cylinder",
         {"kind", "name", "point", "axis", "radius", "velocity", "stiffness_n", "stiffness_s", "friction"}},
        {"contacts", {"ball_ball", "ball_wall", "burgers", "shear_carry"}},
        {"contacts.burgers", {"k_maxwell", "c_maxwell", "k_kelvin", "c_kelvin", "shear_ratio"}},
        {"bonds law=parallel_bond", {"law", "modulus", "stiffness_ratio", "radius_multiplier", "gap_tolerance", "pairs",
                                     "tensile_strength", "shear_strength", "coupling"}},
        {"bonds law=burgers_bond", {"law", "maxwell_modulus", "maxwell_viscosity", "kelvin_modulus", "kelvin_viscosity",
                                    "contact_k_maxwell", "contact_c_maxwell", "contact_k_kelvin", "contact_c_kelvin",
                                    "stiffness_ratio", "radius_multiplier", "gap_tolerance", "pairs", "tensile_strength",
                                    "shear_strength", "coupling"}},
        {"bonds law=none", {"law"}},
        {"strength distribution=constant", {"distribution", "value"}},
        {"strength distribution=normal", {"distribution", "mean", "std"}},
        {"strength distribution=weibull", {"distribution", "shape", "scale"}},
        {"output", {"directory", "stem", "history_every", "snapshot_every", "track_balls", "track_bonds"}},
        {"schedule[]", {"at", "boundary", "wall", "velocity", "spin", "force", "moment", "stress"}},
        {"start", {"specimen"}},
        {"servo[]", {"wall", "stress", "area", "gain", "max_speed", "ramp_time"}},
        {"specimen", {"material", "diameter", "height", "solid_fraction", "seed", "equilibrium_ratio", "settle_ratio",
                      "seating_stress", "remove_mould", "wall_friction", "friction_during_packing", "file", "grading",
                      "clumps"}},
        {"specimen.clumps", {"fraction", "aspect_ratio"}},
        {"specimen.grading", {"sieve", "passing", "cutoff", "source"}},
        {"test[] kind=uniaxial", {"kind", "name", "strain_rate", "target_strain", "unload", "record_every", "fit_fraction"}},
        {"test[] kind=creep", {"kind", "name", "stress", "ramp_time", "duration", "gain", "max_speed", "record_every"}},
        {"test[] kind=none", {"kind", "name"}},
    };
    return schema;
}

const std::vector<std::string>& schema_keys(const std::string& table)
{
    for (const SceneTable& t : scene_schema())
        if (t.table == table) return t.keys;
    throw InvariantError("scene_schema() names no table \"" + table + "\"");
}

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
const auto servo_gain = [](double a) {   // lab/lab_tests.hpp servo_speed()
    return a > 0.0 && a < 1.0 ? std::string() : std::string("must be in (0, 1): the servo is stable below 1");
};

std::string index_path(const char* key, std::size_t i) { return std::string(key) + "[" + std::to_string(i) + "]"; }

// ---- [run] ---------------------------------------------------------------------------
struct RunInput {
    std::optional<double> dt, dt_safety, duration;
    std::optional<std::int64_t> steps;
    bool allow_initial_overlap = false;
};

RunInput read_run(TomlReader& r, const toml::table& root, Scene& s, bool lab, bool from_specimen = false)
{
    RunInput in;
    const toml::table* t = r.table(root, "", "run", !lab);
    if (!t) return in;
    r.known_keys(*t, "run", schema_keys("run"));
    Settings& st = s.world.settings;
    in.steps = r.integer(*t, "run", "steps", false, 1, max_run_steps);
    in.duration = r.number(*t, "run", "duration", false, "s", positive);
    in.dt = r.number(*t, "run", "dt", false, "s", positive);
    in.dt_safety = r.number(*t, "run", "dt_safety", false, "-", positive);
    if (lab) {   // the specimen's time step is known only once it is made; the [[test]]s set the length
        if (t->get("steps") || t->get("duration"))
            r.problem(t->get("steps") ? "run.steps" : "run.duration", "", "not used with [specimen]: each [[test]] sets its own length");
        if (t->get("dt")) r.problem("run.dt", "", "not used with [specimen]: give run.dt_safety (default 0.8)");
        if (t->get("allow_initial_overlap"))
            r.problem("run.allow_initial_overlap", "", "not used with [specimen]: the packing makes the balls");
    } else {
        if (in.steps.has_value() == in.duration.has_value() && !t->get("steps") == !t->get("duration"))
            r.problem("run.steps", "", "give exactly one of run.steps and run.duration");
        if (!t->get("dt") == !t->get("dt_safety") && !(from_specimen && !t->get("dt")))
            r.problem("run.dt", "", "give exactly one of run.dt [s] and run.dt_safety (fraction of the estimated limit)"
                                    + std::string(from_specimen ? ", or neither: the saved specimen's rule" : ""));
    }
    if (!lab) {   // the engine takes the time step from this rule when the run starts
        if (in.dt) {   // over a saved specimen's rule too
            st.dt_fixed = *in.dt;
            st.dt_safety = 0.0;
            st.dt_follows_estimate = false;
        }
        if (in.dt_safety) {
            st.dt_safety = *in.dt_safety;
            st.dt_fixed = 0.0;
        }
    }
    if (auto v = r.boolean(*t, "run", "allow_initial_overlap")) in.allow_initial_overlap = *v;
    if (auto v = r.integer(*t, "run", "seed", false, 0, std::numeric_limits<std::int64_t>::max())) s.seed = static_cast<std::uint64_t>(*v);
    if (auto v = r.number(*t, "run", "local_damping", false, "-", [](double a) {
            return a >= 0.0 && a < 1.0 ? std::string() : std::string("must be in [0, 1)");
        }))
        st.local_damping = *v;
    if (auto v = r.vector3(*t, "run", "gravity", false, "m/s^2")) st.gravity = *v;
    if (auto v = r.boolean(*t, "run", "allow_unstable_dt")) st.allow_unstable_dt = *v;
    if (in.dt_safety && *in.dt_safety > 1.0 && !st.allow_unstable_dt)   // above the limit by construction
        r.problem("run.dt_safety", format_number(*in.dt_safety),
                  "must be <= 1 (a fraction of the estimated stable limit) unless run.allow_unstable_dt = true");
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
        r.known_keys(*m, path, schema_keys("materials.NAME"));
        Material mat;
        mat.name = std::string(k.str());
        mat.density = r.number(*m, path, "density", true, "kg/m^3", positive).value_or(0.0);
        mat.contact_modulus = r.number(*m, path, "contact_modulus", true, "Pa", positive).value_or(0.0);
        mat.stiffness_ratio = r.number(*m, path, "stiffness_ratio", true, "-", positive).value_or(0.0);
        mat.friction = r.number(*m, path, "friction", true, "-", non_negative).value_or(0.0);
        index[mat.name] = static_cast<int>(w.materials.size());
        w.materials.push_back(mat);
    }
    if (w.materials.empty() && !r.reported("materials")) r.problem("materials", "{}", "must name at least one material");
    return index;
}

std::optional<int> material_ref(TomlReader& r, const toml::table& t, const std::string& path,
                                const std::map<std::string, int>& materials)
{
    auto name = r.text(t, path, "material", true);
    if (!name) return std::nullopt;
    auto it = materials.find(*name);
    if (it != materials.end()) return it->second;
    if (r.reported("materials")) return std::nullopt;   // the materials themselves were reported
    std::string list;
    for (const auto& [k, v] : materials) list += (list.empty() ? "" : ", ") + k;
    r.problem(TomlReader::join(path, "material"), "\"" + *name + "\"", "unknown material; defined: " + list);
    return std::nullopt;
}

void add_ball(World& w, const Vec3& x, double radius, int material)
{
    w.balls.push_back(make_ball(x, radius, w.materials[material].density, material));
}

// Where ball `id` came from: "balls[i]" or "generate[k]" (the first ball of each entry, in order).
using BallSources = std::vector<std::pair<BallId, std::string>>;

// ---- the size of what a scene builds ------------------------------------------------------
// Balls a generator or a mould would make, counted before anything is made, so a length typed
// in the wrong unit is refused rather than exhausting memory.
double hcp_count(double r, const Vec3& lo, const Vec3& hi)
{
    const Vec3 span = hi - lo - Vec3::Constant(2.0 * r);   // room for the centres [m]
    return (span.x() / (2.0 * r) + 1.0) * (span.y() / (std::sqrt(3.0) * r) + 1.0)
         * (span.z() / (2.0 * std::sqrt(2.0 / 3.0) * r) + 1.0);   // spacings of specimen/lattice.cpp
}

// An upper bound of the particles packing makes: each grading interval's volume filled with its
// smallest size (specimen/grading.hpp sample_diameters).
double specimen_count(const PackingSpec& p)
{
    const double solid = p.solid_fraction * std::numbers::pi * p.mould_diameter_m * p.mould_diameter_m / 4.0
                       * p.mould_height_m;   // [m^3]
    double n = 0.0;
    for (const GradingInterval& iv : modelled_intervals(p.grading)) n += iv.mass_fraction * solid / sphere_volume(iv.d_lo);
    return n;
}

// False (and a problem naming `field`) when `more` balls on top of `have` exceed max_balls.
bool room_for(TomlReader& r, const std::string& field, const std::string& value, double more, std::size_t have)
{
    if (more + static_cast<double>(have) <= static_cast<double>(max_balls)) return true;
    std::ostringstream why;
    why << "makes about " << format_number(std::round(more)) << " balls; a scene may have at most "
        << format_number(static_cast<double>(max_balls)) << " (about " << max_balls * bytes_per_ball / 1000000000
        << " GB)";
    r.problem(field, value, why.str());
    return false;
}

// ---- [[balls]] and [[generate]] ---------------------------------------------------------
BallSources read_balls(TomlReader& r, const toml::table& root, World& w, const std::map<std::string, int>& materials)
{
    BallSources sources;
    const auto balls = r.tables(root, "", "balls");
    for (std::size_t i = 0; i < balls.size(); ++i) {
        const toml::table& t = *balls[i];
        const std::string path = index_path("balls", i);
        r.known_keys(t, path, schema_keys("balls[]"));
        auto x = r.vector3(t, path, "position", true, "m");
        auto radius = r.number(t, path, "radius", true, "m", positive);
        auto mat = material_ref(r, t, path, materials);
        if (!x || !radius || !mat) continue;
        if (!room_for(r, path, "", 1.0, w.balls.size())) break;
        sources.emplace_back(static_cast<BallId>(w.balls.size()), path);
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
        sources.emplace_back(static_cast<BallId>(w.balls.size()), path);
        if (*kind == "hcp") {
            r.known_keys(t, path, schema_keys("generate[] kind=hcp"));
            auto mat = material_ref(r, t, path, materials);
            auto radius = r.number(t, path, "radius", true, "m", positive);
            auto lo = r.vector3(t, path, "box_min", true, "m");
            auto hi = r.vector3(t, path, "box_max", true, "m");
            if (!mat || !radius || !lo || !hi) continue;
            if (((*hi - *lo).array() < 2.0 * *radius).any()) {
                r.problem(path + ".box_max", "", "box must be at least one diameter wide on every axis [m]");
                continue;
            }
            if (!room_for(r, path + ".radius", format_number(*radius) + " in the box", hcp_count(*radius, *lo, *hi),
                          w.balls.size()))
                continue;
            for (const Vec3& x : hcp_lattice(*radius, *lo, *hi)) add_ball(w, x, *radius, *mat);
        } else if (*kind == "fcc") {
            r.known_keys(t, path, schema_keys("generate[] kind=fcc"));
            auto mat = material_ref(r, t, path, materials);
            auto radius = r.number(t, path, "radius", true, "m", positive);
            auto a = r.number(t, path, "lattice_constant", true, "m", positive);
            auto cells = r.vector3(t, path, "cells", true, "-");
            auto origin = r.vector3(t, path, "origin", false, "m");
            if (!mat || !radius || !a || !cells) continue;
            if ((cells->array() < 1.0).any() || (cells->array() != cells->array().round()).any()) {
                r.problem(path + ".cells", node_text(*t.get("cells")), "must be three integers >= 1");
                continue;
            }
            if (!room_for(r, path + ".cells", node_text(*t.get("cells")), 4.0 * cells->prod(), w.balls.size())) continue;
            const Eigen::Vector3i n = cells->cast<int>();
            for (const Vec3& x : fcc_lattice(*a, n, origin.value_or(Vec3::Zero()))) add_ball(w, x, *radius, *mat);
        } else {
            r.known_keys(t, path, schema_keys("generate[] kind=chain"));
            auto mat = material_ref(r, t, path, materials);
            auto radius = r.number(t, path, "radius", true, "m", positive);
            auto count = r.integer(t, path, "count", true, 2, max_balls);
            auto origin = r.vector3(t, path, "origin", false, "m");
            if (!mat || !radius || !count) continue;
            if (!room_for(r, path + ".count", std::to_string(*count), static_cast<double>(*count), w.balls.size())) continue;
            for (const Vec3& x : chain_positions(static_cast<int>(*count), *radius, origin.value_or(Vec3::Zero())))
                add_ball(w, x, *radius, *mat);
        }
    }
    if (balls.empty() && gens.empty() && !r.reported("balls") && !r.reported("generate"))
        r.problem("balls", "", "the scene has no balls: add [[balls]] or [[generate]]");
    return sources;
}

// ---- initial overlaps ------------------------------------------------------------------------

std::string source_of(const BallSources& sources, BallId id)
{
    auto it = std::upper_bound(sources.begin(), sources.end(), id,
                               [](BallId x, const auto& s) { return x < s.first; });
    return it == sources.begin() ? "balls" : std::prev(it)->second;
}

// Ball pairs and balls and walls that start overlapped by more than initial_overlap_fraction of
// the smaller radius are refused, in one line naming the first pair, unless the scene
// says so (run.allow_initial_overlap): a radius typed in the wrong unit would otherwise start
// with stored energy nobody asked for. A cell grid of side 2 max radius finds the pairs.
void check_initial_overlaps(TomlReader& r, const World& w, const BallSources& sources)
{
    const std::string allowed = "at most " + format_number(100.0 * initial_overlap_fraction)
                              + " % of the smaller radius at the start (set run.allow_initial_overlap = true if intended)";
    double r_max = 0.0;
    for (const Ball& b : w.balls) r_max = std::max(r_max, b.radius);
    const double cell = 2.0 * r_max;   // [m]
    using Key = std::array<std::int64_t, 3>;
    const auto key_of = [&](const Vec3& x) {
        return Key{static_cast<std::int64_t>(std::floor(x.x() / cell)), static_cast<std::int64_t>(std::floor(x.y() / cell)),
                   static_cast<std::int64_t>(std::floor(x.z() / cell))};
    };
    // Positions beyond this many cells from the origin cannot be hashed: a position typed in the
    // wrong unit is then found by the pair test against every ball (there are few such scenes).
    constexpr double max_cells = 1e15;
    std::map<Key, std::vector<BallId>> grid;
    std::vector<BallId> far;
    for (BallId i = 0; i < static_cast<BallId>(w.balls.size()); ++i) {
        if ((w.balls[i].position.array().abs() / cell < max_cells).all()) grid[key_of(w.balls[i].position)].push_back(i);
        else far.push_back(i);
    }
    std::size_t pairs = 0;
    std::string first;
    BallId first_a = 0, first_b = 0;
    const auto test_pair = [&](BallId a, BallId b) {
        const Ball &x = w.balls[a], &y = w.balls[b];
        const double overlap = x.radius + y.radius - (y.position - x.position).norm();   // [m]
        if (!(overlap > initial_overlap_fraction * std::min(x.radius, y.radius))) return;
        ++pairs;
        if (!first.empty() && std::pair(std::min(a, b), std::max(a, b)) > std::pair(first_a, first_b)) return;
        first_a = std::min(a, b);
        first_b = std::max(a, b);
        std::ostringstream v;
        v << "ball " << first_a << " (r = " << format_number(w.balls[first_a].radius) << " m) and ball " << first_b
          << " (r = " << format_number(w.balls[first_b].radius) << " m) overlap by " << format_number(overlap) << " m";
        first = v.str();
    };
    for (const auto& [k, ids] : grid)
        for (std::int64_t dx = -1; dx <= 1; ++dx)
            for (std::int64_t dy = -1; dy <= 1; ++dy)
                for (std::int64_t dz = -1; dz <= 1; ++dz) {
                    auto other = grid.find(Key{k[0] + dx, k[1] + dy, k[2] + dz});
                    if (other == grid.end()) continue;
                    for (BallId a : ids)
                        for (BallId b : other->second)
                            if (a < b) test_pair(a, b);
                }
    for (BallId a : far)
        for (BallId b = 0; b < static_cast<BallId>(w.balls.size()); ++b)
            if (b != a && (b > a || std::find(far.begin(), far.end(), b) == far.end())) test_pair(a, b);
    // The ball-wall overlaps, counted over every wall; the first one found is named.
    std::size_t on_walls = 0;
    std::string first_wall, wall_field;
    for (std::size_t k = 0; k < w.walls.size(); ++k) {
        const Wall& wall = w.walls[k];
        for (BallId i = 0; i < static_cast<BallId>(w.balls.size()); ++i) {
            const Ball& b = w.balls[i];
            const Vec3 d = b.position - wall.point;
            const double overlap = wall.kind == Wall::Kind::plane
                                     ? b.radius - d.dot(wall.direction)
                                     : (d - d.dot(wall.direction) * wall.direction).norm() + b.radius - wall.radius;
            if (!(overlap > initial_overlap_fraction * b.radius)) continue;
            if (on_walls++ > 0) continue;
            wall_field = source_of(sources, i) + ", " + index_path("walls", k);
            first_wall = "ball " + std::to_string(i) + " (r = " + format_number(b.radius) + " m) overlaps wall " + wall.name
                       + " by " + format_number(overlap) + " m";
        }
    }
    // One line for all of them: a wrong radius overlaps everything near it.
    std::string also;
    if (pairs > 1 || (pairs > 0 && on_walls > 0))
        also = " (" + std::to_string(pairs) + " ball pair(s), " + std::to_string(on_walls) + " ball-wall overlap(s) in all)";
    else if (on_walls > 1)
        also = " (" + std::to_string(on_walls) + " ball-wall overlaps in all)";
    if (pairs > 0) {
        const std::string a = source_of(sources, first_a), b = source_of(sources, first_b);
        r.problem(a == b ? a : a + ", " + b, first + also, allowed);
    } else if (on_walls > 0) {
        r.problem(wall_field, first_wall + also, allowed);
    }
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
        r.known_keys(t, path, schema_keys("boundary[]"));
        std::vector<BallId>& chosen = selections.emplace_back();
        if (const toml::node* ids = t.get("ids")) {
            for (const char* key : {"axis", "below", "above"})
                if (const toml::node* n = t.get(key))
                    r.problem(path + "." + key, node_text(*n), "ignored with ids (ids selects the balls): give ids or axis");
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
            if (chosen.empty() && (below || above))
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
            r.known_keys(t, path, schema_keys("walls[] kind=plane"));
            wall.kind = Wall::Kind::plane;
            auto p = r.vector3(t, path, "point", true, "m");
            auto n = r.vector3(t, path, "normal", true, "-");
            if (p) wall.point = *p;
            if (n) {
                if (n->norm() == 0.0) r.problem(path + ".normal", "[0, 0, 0]", "must be a non-zero vector (towards the balls)");
                else wall.direction = n->normalized();
            }
        } else {
            r.known_keys(t, path, schema_keys("walls[] kind=cylinder"));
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
        r.known_keys(*t, path, schema_keys("strength distribution=constant"));
        d.kind = StrengthDistribution::Kind::constant;
        d.value = r.number(*t, path, "value", true, "Pa", positive).value_or(0.0);
    } else if (*kind == "normal") {
        r.known_keys(*t, path, schema_keys("strength distribution=normal"));
        d.kind = StrengthDistribution::Kind::normal;
        d.mean = r.number(*t, path, "mean", true, "Pa", positive).value_or(0.0);
        d.std = r.number(*t, path, "std", true, "Pa", positive).value_or(0.0);
    } else {
        r.known_keys(*t, path, schema_keys("strength distribution=weibull"));
        d.kind = StrengthDistribution::Kind::weibull;
        d.shape = r.number(*t, path, "shape", true, "-", positive).value_or(0.0);
        d.scale = r.number(*t, path, "scale", true, "Pa", positive).value_or(0.0);
    }
    return d;
}

// The constants of a Burger's bond (theory.md §6.2): the mastic's four moduli, or four
// per-contact constants of its normal channel; one set, whole. Both sets given: each key of
// the smaller (the per-contact one on a tie) is a problem; part of a set: each missing key.
BurgersBondInput read_burgers_bond_input(TomlReader& r, const toml::table& t)
{
    struct Key {
        const char* name;
        const char* unit;
    };
    using Set = std::array<Key, 4>;
    const Set mastic = {{{"maxwell_modulus", "Pa"}, {"maxwell_viscosity", "Pa s"}, {"kelvin_modulus", "Pa"},
                         {"kelvin_viscosity", "Pa s"}}};
    const Set per_contact = {{{"contact_k_maxwell", "N/m"}, {"contact_c_maxwell", "N s/m"},
                              {"contact_k_kelvin", "N/m"}, {"contact_c_kelvin", "N s/m"}}};
    const auto given = [&](const Set& set) {
        return std::count_if(set.begin(), set.end(), [&](const Key& k) { return t.get(k.name) != nullptr; });
    };
    const auto described = [&](const Set& set) {
        std::string keys;
        for (const Key& k : set) keys += (keys.empty() ? "" : ", ") + std::string(k.name) + " [" + k.unit + "]";
        return (&set == &mastic ? "the mastic's moduli (" : "the per-contact constants (") + keys + ")";
    };
    const auto n_mastic = given(mastic), n_per_contact = given(per_contact);
    if (n_mastic == 0 && n_per_contact == 0) {
        r.problem("bonds", "", "a burgers_bond needs " + described(mastic) + " or " + described(per_contact));
        return MasticBurgers{};
    }
    if (n_mastic > 0 && n_per_contact > 0) {
        const bool keep_mastic = n_mastic >= n_per_contact;
        const Set& kept = keep_mastic ? mastic : per_contact;
        for (const Key& k : keep_mastic ? per_contact : mastic)
            if (const toml::node* n = t.get(k.name))
                r.problem(TomlReader::join("bonds", k.name), node_text(*n),
                          "not beside " + described(kept) + ": give one set of Burger's constants, not both");
        return MasticBurgers{};
    }
    const Set& set = n_mastic > 0 ? mastic : per_contact;
    std::array<double, 4> v{};
    for (std::size_t i = 0; i < set.size(); ++i) {
        if (!t.get(set[i].name)) {   // the four go together
            r.problem(TomlReader::join("bonds", set[i].name), "",
                      std::string("missing; required [") + set[i].unit + "] with the rest of " + described(set));
            continue;
        }
        v[i] = r.number(t, "bonds", set[i].name, true, set[i].unit, positive).value_or(0.0);
    }
    if (&set == &mastic) return MasticBurgers{v[0], v[1], v[2], v[3]};   // per-area fibres by rule 4
    return PerContactBurgers{v[0], v[1], v[2], v[3]};                    // the normal channel itself
}

// Bonds by pair or gap are made only when every ball was read (`balls_complete`): ids would
// be off otherwise. Returns whether [bonds] was read without a problem.
bool read_laws(TomlReader& r, const toml::table& root, Scene& s, bool balls_complete)
{
    World& w = s.world;
    if (const toml::table* t = r.table(root, "", "contacts", true)) {
        r.known_keys(*t, "contacts", schema_keys("contacts"));
        const auto ball_ball = r.choice(*t, "contacts", "ball_ball", true, {"linear", "burgers", "none"});
        if (ball_ball)
            w.ball_ball_law = *ball_ball == "linear" ? BallBallLaw::linear
                            : *ball_ball == "burgers" ? BallBallLaw::burgers : BallBallLaw::none;
        const bool burgers = w.ball_ball_law == BallBallLaw::burgers;
        if (const toml::table* b = r.table(*t, "contacts", "burgers", burgers)) {
            // Per-contact constants of the point contact's normal channel (theory.md §5, §6.2).
            const std::string path = "contacts.burgers";
            r.known_keys(*b, path, schema_keys("contacts.burgers"));
            if (!burgers && ball_ball)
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
        if (auto v = r.choice(*t, "contacts", "shear_carry", false, {"rotate", "project"})) {   // theory.md §0.4
            w.settings.shear_projected = *v == "project";
            if (ball_ball && w.ball_ball_law != BallBallLaw::linear && t->get("ball_wall") && !w.ball_wall_law)
                r.problem("contacts.shear_carry", quoted_text(*v), "applies to linear contacts only: this scene has none");
        }
    }
    const toml::table* t = r.table(root, "", "bonds", false);
    if (!t) return !r.reported("bonds");
    const std::size_t before = r.count();
    auto law = r.choice(*t, "bonds", "law", true, {"parallel_bond", "burgers_bond", "none"});
    if (law && *law == "none")
        for (auto&& [k, v] : *t)
            if (k.str() != "law")
                r.problem("bonds." + std::string(k.str()), node_text(v), "ignored: bonds.law = \"none\" makes no bonds");
    if (!law || *law == "none") return r.count() == before;
    BondSpec spec;
    spec.seed = s.seed;
    if (*law == "parallel_bond") {
        r.known_keys(*t, "bonds", schema_keys("bonds law=parallel_bond"));
        spec.law = BondSpec::Law::parallel_bond;
        spec.modulus = r.number(*t, "bonds", "modulus", true, "Pa", positive).value_or(0.0);
    } else {
        r.known_keys(*t, "bonds", schema_keys("bonds law=burgers_bond"));
        spec.law = BondSpec::Law::burgers_bond;
        spec.burgers = read_burgers_bond_input(r, *t);
    }
    spec.stiffness_ratio = r.number(*t, "bonds", "stiffness_ratio", true, "-", positive).value_or(0.0);
    // What acts at a bonded pair that also overlaps (theory.md §6.3): the bond beside the
    // ball-ball contact law (default), or the bond alone until it breaks.
    if (auto v = r.choice(*t, "bonds", "coupling", false, {"bond_and_contact", "bond_only"}))
        spec.bond_only = *v == "bond_only";
    spec.radius_multiplier = r.number(*t, "bonds", "radius_multiplier", true, "-", [](double l) {
        return l > 0.0 && l <= 1.0 ? std::string() : std::string("must be in (0, 1]");
    }).value_or(0.0);
    auto tensile = read_strength(r, *t, "bonds", "tensile_strength");
    auto shear = read_strength(r, *t, "bonds", "shear_strength");
    auto gap = r.number(*t, "bonds", "gap_tolerance", false, "m", non_negative);
    const auto n_balls = static_cast<std::int64_t>(w.balls.size());
    const auto pairs = balls_complete
                         ? ball_pairs(r, *t, "bonds", "pairs", n_balls,
                                      "must be [[a, b], ...] with distinct ball ids in [0, " + std::to_string(n_balls) + ")")
                               .value_or(std::vector<std::pair<BallId, BallId>>{})
                         : std::vector<std::pair<BallId, BallId>>{};
    if (!gap && !t->get("pairs") && !t->get("gap_tolerance"))
        r.problem("bonds.gap_tolerance", "", "give bonds.gap_tolerance [m] (bond every pair closer) and/or bonds.pairs");
    if (r.count() != before || !balls_complete || !tensile || !shear) return false;
    spec.tensile = *tensile;
    spec.shear = *shear;
    if (s.specimen) {   // bonded after packing (specimen/preparation.hpp): by gap only
        if (t->get("pairs")) r.problem("bonds.pairs", "", "not used with [specimen]: the balls are made at run time; give bonds.gap_tolerance [m]");
        if (!gap) r.problem("bonds.gap_tolerance", "", "required with [specimen] [m]");
        s.specimen->bonds = spec;
        s.specimen->gap_tolerance = gap.value_or(0.0);
        return r.count() == before;
    }
    s.bonds = spec;
    if (!pairs.empty()) bond_pairs(w, spec, pairs);
    if (gap) bond_close_pairs(w, spec, *gap);
    return true;
}

// ---- [output] ---------------------------------------------------------------------------
// Tracked balls and bonds are checked only against a complete set of balls and bonds.
void read_output(TomlReader& r, const toml::table& root, Scene& s, bool balls_complete, bool bonds_complete)
{
    const toml::table* t = r.table(root, "", "output", false);
    s.output.stem = s.name;
    if (!t) return;
    r.known_keys(*t, "output", schema_keys("output"));
    if (auto v = r.text(*t, "output", "directory", false)) s.output.directory = *v;
    if (auto v = r.text(*t, "output", "stem", false)) {
        if (const std::string why = file_name_rule(*v); why.empty()) s.output.stem = *v;
        else r.problem("output.stem", quoted_text(*v), why);
    }
    if (auto v = r.integer(*t, "output", "history_every", false, 1)) s.output.history_every = static_cast<int>(*v);
    if (auto v = r.integer(*t, "output", "snapshot_every", false, 0)) s.output.snapshot_every = static_cast<int>(*v);
    if (s.specimen) {
        for (const char* key : {"history_every", "track_balls", "track_bonds"})
            if (t->get(key))
                r.problem(std::string("output.") + key, "", "not used with [specimen] (each [[test]] has record_every)");
        return;
    }
    if (!balls_complete) return;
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
    if (!bonds_complete) return;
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

// A wall named by its name ("top_platen") or its index in the World's walls.
std::optional<int> wall_ref(TomlReader& r, const toml::table& t, const std::string& path, const World& w)
{
    const toml::node* n = t.get("wall");
    if (!n) {
        r.problem(path + ".wall", "", "is required: the name or index of a wall");
        return std::nullopt;
    }
    std::string names;
    for (const Wall& wall : w.walls) names += (names.empty() ? "" : ", ") + ("\"" + wall.name + "\"");
    const std::string allowed = w.walls.empty() ? std::string("the scene has no wall")
                                                : "the name or index (0 to " + std::to_string(w.walls.size() - 1)
                                                      + ") of a wall: " + names;
    if (auto k = n->value<std::int64_t>(); k && n->is_integer()) {
        if (*k >= 0 && *k < static_cast<std::int64_t>(w.walls.size())) return static_cast<int>(*k);
    } else if (auto name = n->value<std::string>()) {
        for (std::size_t k = 0; k < w.walls.size(); ++k)
            if (w.walls[k].name == *name) return static_cast<int>(k);
    }
    r.problem(path + ".wall", node_text(*n), allowed);
    return std::nullopt;
}

// ---- [start]: a scene of balls that starts from a saved specimen ---------------------------
// The World (balls, clumps, bonds and their state, walls, laws, materials, time-step rule) is
// the one a [specimen] scene saved (drivers/lab_run.hpp STEM_specimen.h5, io/checkpoint.hpp);
// the scene adds [run], [[servo]], [[schedule]] and [output]. Returns false when it is refused.
bool read_start(TomlReader& r, const toml::table& root, Scene& s)
{
    const toml::table* t = r.table(root, "", "start", true);
    if (!t) return false;
    r.known_keys(*t, "start", schema_keys("start"));
    for (const char* key : {"materials", "balls", "generate", "boundary", "walls", "contacts", "bonds"})
        if (root.get(key))
            r.problem(key, "", "not used with [start]: the saved specimen brings its balls, walls, materials and laws");
    const std::optional<std::string> file = r.text(*t, "start", "specimen", true);
    if (!file) return false;
    s.start_specimen = *file;
    const std::string value = "\"" + *file + "\"";
    if (!std::filesystem::is_regular_file(*file)) {
        r.problem("start.specimen", value, "no such file: give a STEM_specimen.h5 saved by a [specimen] scene "
                                           "(a path as given, from the working directory)");
        return false;
    }
    try {
        s.world = load_checkpoint(*file);
    } catch (const std::exception& e) {
        r.problem("start.specimen", value, std::string("must be a specimen saved by a [specimen] scene: ") + e.what());
        return false;
    }
    return true;
}

// ---- [[servo]]: walls whose velocity holds a stress (lab/lab_tests.hpp WallServo) ----------
void read_servos(TomlReader& r, const toml::table& root, Scene& s)
{
    const auto entries = r.tables(root, "", "servo");
    const World& w = s.world;
    for (std::size_t i = 0; i < entries.size(); ++i) {
        const toml::table& t = *entries[i];
        const std::string path = index_path("servo", i);
        r.known_keys(t, path, schema_keys("servo[]"));
        WallServo servo;
        const std::optional<int> k = wall_ref(r, t, path, w);
        servo.stress = r.number(t, path, "stress", true, "Pa", non_negative).value_or(0.0);
        servo.max_speed = r.number(t, path, "max_speed", true, "m/s", positive).value_or(0.0);
        if (auto v = r.number(t, path, "gain", false, "-", servo_gain))
            servo.gain = *v;
        if (auto v = r.number(t, path, "ramp_time", false, "s", non_negative)) servo.ramp_time = *v;
        servo.ramp_from = servo.stress;   // no ramp before the first change
        auto area = r.number(t, path, "area", false, "m^2", positive);
        if (!k) continue;
        servo.wall = *k;
        if (w.walls[*k].kind != Wall::Kind::plane) {
            r.problem(path + ".wall", "\"" + w.walls[*k].name + "\"", "must be a plane wall (a servo moves it along its normal)");
            continue;
        }
        if (std::any_of(s.servos.begin(), s.servos.end(), [&](const WallServo& x) { return x.wall == *k; }))
            r.problem(path + ".wall", "\"" + w.walls[*k].name + "\"", "has a servo already");
        if (!area) {
            try {   // a platen of a specimen: its initial cross-section, as the lab tests use (lab/gauges.hpp)
                area = specimen_gauges(w).area0;
            } catch (const std::invalid_argument&) {
                r.problem(path + ".area", "", "is required here (no specimen platens to take it from) [m^2]");
                continue;
            }
        }
        servo.area = *area;
        s.servos.push_back(servo);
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
        r.known_keys(t, path, schema_keys("schedule[]"));
        ScheduledChange c;
        auto at = r.number(t, path, "at", true, "s", non_negative);
        c.velocity = r.vector3(t, path, "velocity", false, "m/s");
        c.spin = r.vector3(t, path, "spin", false, "rad/s");
        c.force = r.vector3(t, path, "force", false, "N");
        c.moment = r.vector3(t, path, "moment", false, "N m");
        c.stress = r.number(t, path, "stress", false, "Pa", non_negative);
        if (!t.get("velocity") && !t.get("spin") && !t.get("force") && !t.get("moment") && !t.get("stress"))
            r.problem(path, "", "give at least one of velocity [m/s], spin [rad/s], force [N], moment [N m], stress [Pa]");
        if (t.get("stress") && t.get("velocity"))
            r.problem(path + ".stress", node_text(*t.get("stress")), "give velocity or stress, not both");
        const bool by_boundary = t.get("boundary") != nullptr, by_wall = t.get("wall") != nullptr;
        if (by_boundary == by_wall) {
            r.problem(path + ".boundary", "",
                      "give exactly one of boundary (index of a [[boundary]] entry) and wall (name or index of a wall)");
            continue;
        }
        if (by_boundary) {
            const auto n = static_cast<std::int64_t>(boundaries.size());
            auto k = r.integer(t, path, "boundary", true, 0);
            if (k && (r.reported("boundary") || (*k < n && r.reported(index_path("boundary", static_cast<std::size_t>(*k))))))
                continue;   // the entry it names was reported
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
            if (r.reported("walls")) continue;   // the walls it names were reported
            const std::optional<int> k = wall_ref(r, t, path, w);
            if (!k) continue;
            c.wall = *k;
            for (const char* key : {"spin", "force", "moment"})
                if (const toml::node* v = t.get(key))
                    r.problem(path + "." + key, node_text(*v), "a wall takes velocity [m/s] or stress [Pa] (a servo wall)");
            if (c.stress && !r.reported("servo")
                && std::none_of(s.servos.begin(), s.servos.end(), [&](const WallServo& x) { return x.wall == *k; })) {
                std::string held;   // what the [[servo]] entries hold instead
                for (std::size_t j = 0; j < s.servos.size(); ++j)
                    held += (held.empty() ? " (" : ", ") + index_path("servo", j) + " holds " + w.walls[s.servos[j].wall].name;
                r.problem(path + ".stress", node_text(*t.get("stress")),
                          "sets the target of a servo wall: wall " + w.walls[*k].name + " has no [[servo]] entry"
                              + (held.empty() ? "" : held + ")"));
            }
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
                   const std::optional<double>& dt_safety, const std::string& fingerprint, bool materials_complete)
{
    const toml::table* t = r.table(root, "", "specimen", true);
    if (!t) return;
    const std::size_t before = r.count();
    r.known_keys(*t, "specimen", schema_keys("specimen"));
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
        r.known_keys(*c, "specimen.clumps", schema_keys("specimen.clumps"));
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
        r.known_keys(*g, path, schema_keys("specimen.grading"));
        p.grading.sieve_m = r.numbers(*g, path, "sieve", true, "m").value_or(std::vector<double>{});
        p.grading.passing = r.numbers(*g, path, "passing", true, "%").value_or(std::vector<double>{});
        p.grading.cutoff_m = r.number(*g, path, "cutoff", true, "m", positive).value_or(0.0);
        r.text(*g, path, "source", false);
        if (g->get("sieve") && g->get("passing") && !p.grading.sieve_m.empty() && !p.grading.passing.empty()
            && p.grading.sieve_m.size() != p.grading.passing.size())
            r.problem(path + ".passing", std::to_string(p.grading.passing.size()) + " values",
                      "must have one value per sieve (" + std::to_string(p.grading.sieve_m.size()) + ")");
    }
    if (r.count() == before && materials_complete) {
        for (const Problem& q : check(p, "specimen")) {
            // check() names PackingSpec fields; map them to the scene's keys
            std::string field = q.field;
            for (auto [from, to] : {std::pair{"mould_diameter_m", "diameter"}, std::pair{"mould_height_m", "height"},
                                    std::pair{"grading.sieve_m", "grading.sieve"}, std::pair{"grading.cutoff_m", "grading.cutoff"}})
                if (auto at = field.find(from); at != std::string::npos) field.replace(at, std::string(from).size(), to);
            r.problem(field, q.value, q.allowed);
        }
    }
    if (r.count() == before && materials_complete) {
        std::ostringstream mould;
        mould << "diameter = " << format_number(p.mould_diameter_m) << " m, height = " << format_number(p.mould_height_m)
              << " m, solid_fraction = " << format_number(p.solid_fraction) << ", grading.cutoff = "
              << format_number(p.grading.cutoff_m) << " m";
        room_for(r, "specimen", mould.str(), specimen_count(p), 0);
    }
    s.specimen_fingerprint = fingerprint;
}

void read_tests(TomlReader& r, const toml::table& root, Scene& s)
{
    const auto tests = r.tables(root, "", "test");
    if (tests.empty() && !r.reported("test")) r.problem("test", "", "missing; a [specimen] scene needs at least one [[test]] (kind = \"uniaxial\" | \"creep\" | \"none\")");
    std::set<std::string> names;
    for (std::size_t i = 0; i < tests.size(); ++i) {
        const toml::table& t = *tests[i];
        const std::string path = index_path("test", i);
        auto kind = r.choice(t, path, "kind", true, {"uniaxial", "creep", "none"});
        if (!kind) continue;
        LabTest test;
        test.name = r.text(t, path, "name", false).value_or(*kind);
        if (!names.insert(test.name).second) r.problem(path + ".name", quoted_text(test.name), "must be unique among the tests");
        // The test's files are STEM_NAME.*: the name and the joined stem are one file name each.
        const std::string file = s.output.stem + "_" + test.name;
        if (std::string why = file_name_rule(test.name); !why.empty())
            r.problem(path + ".name", quoted_text(test.name), why);
        else if (file.size() > max_file_name_bytes)
            r.problem(path + ".name", quoted_text(test.name),
                      "output.stem + \"_\" + name is " + std::to_string(file.size()) + " bytes: at most "
                          + std::to_string(max_file_name_bytes) + " (it names the test's files)");
        if (*kind == "uniaxial") {
            r.known_keys(t, path, schema_keys("test[] kind=uniaxial"));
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
            r.known_keys(t, path, schema_keys("test[] kind=creep"));
            test.kind = LabTest::Kind::creep;
            CreepSpec& c = test.creep;
            c.stress = r.number(t, path, "stress", true, "Pa", positive).value_or(0.0);
            c.ramp_time = r.number(t, path, "ramp_time", true, "s", positive).value_or(0.0);
            c.duration = r.number(t, path, "duration", true, "s", positive).value_or(0.0);
            if (auto v = r.number(t, path, "gain", false, "-", servo_gain)) c.gain = *v;
            if (auto v = r.number(t, path, "max_speed", false, "m/s", positive)) c.max_speed = *v;
            if (auto v = r.integer(t, path, "record_every", false, 1)) c.record_every = static_cast<int>(*v);
        } else {
            r.known_keys(t, path, schema_keys("test[] kind=none"));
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
            // The tests' shear carry: the specimen is always made with the exact one.
            if (auto* c = one.get(key)->as_table(); c && std::string(key) == "contacts") c->erase("shear_carry");
            out << one << '\n';
        }
    if (const toml::node* run = root.get("run"))
        if (const toml::table* t = run->as_table())
            for (const char* key : {"seed", "dt_safety", "local_damping"})
                if (const toml::node* n = t->get(key)) out << "run." << key << " = " << node_text(*n) << '\n';
    return out.str();
}

}  // namespace

namespace {

Scene scene_of(const toml::table& root, const std::string& text, const std::string& path)
{
    Scene s;
    s.path = path;
    s.text = text;
    TomlReader r(path);
    r.known_keys(root, "", schema_keys(""));
    const bool lab = root.get("specimen") != nullptr;   // a graded specimen made at run time, then [[test]]s
    if (lab) {
        s.specimen.emplace();
        for (const char* key : {"balls", "generate", "boundary", "walls", "schedule"})
            if (root.get(key))
                r.problem(key, "", "not used with [specimen]: the specimen, its mould and platens are made at run time");
        for (const char* key : {"start", "servo"})
            if (root.get(key)) r.problem(key, "", "not used with [specimen]: a [start] scene runs on a saved specimen");
    } else if (root.get("test")) {
        r.problem("test", "", "needs a [specimen] table (the [[test]]s run on a prepared specimen)");
    }
    if (const toml::table* t = r.table(root, "", "scene", true)) {
        r.known_keys(*t, "scene", schema_keys("scene"));
        const auto name = r.text(*t, "scene", "name", true);
        s.name = name.value_or("");
        s.description = r.text(*t, "scene", "description", false).value_or("");
        s.time_scale = r.number(*t, "scene", "time_scale", false, "-", positive).value_or(1.0);
        if (const std::string why = file_name_rule(s.name); name && !why.empty())
            r.problem("scene.name", quoted_text(s.name), why);
    }
    const bool from_specimen = !lab && root.get("start") != nullptr;
    if (from_specimen) {   // the saved World first: [run] and [output] read on top of it
        const bool loaded = read_start(r, root, s);
        const RunInput run = read_run(r, root, s, false, true);
        read_output(r, root, s, loaded, loaded);      // ball and bond ids refer to the saved World
        if (loaded) read_servos(r, root, s);          // walls by name: the saved World's
        if (loaded) read_schedule(r, root, s, {});
        r.finish();
        s.key_units = r.units();
        s.steps = run.steps.value_or(0);
        s.duration = run.duration;
        return s;
    }
    const RunInput run = read_run(r, root, s, lab);
    const std::size_t before_materials = r.count();
    const auto materials = read_materials(r, root, s.world);
    const bool materials_complete = r.count() == before_materials;
    if (lab) {
        read_specimen(r, root, s, materials, run.dt_safety, specimen_fingerprint(root), materials_complete);
        read_laws(r, root, s, true);
        read_output(r, root, s, true, true);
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
    // Every table is read, so every problem is listed at once; what refers to balls by id is
    // checked only when every ball was read (a failed entry would shift the ids after it).
    const std::size_t before_balls = r.count();
    const BallSources sources = read_balls(r, root, s.world, materials);
    const bool balls_complete = r.count() == before_balls && !r.reported("materials");   // a ball of a bad material is missing
    std::vector<std::vector<BallId>> boundaries;
    if (balls_complete) boundaries = read_boundaries(r, root, s.world);
    const std::size_t before_walls = r.count();
    read_walls(r, root, s.world);
    const bool walls_complete = r.count() == before_walls;
    const bool bonds_complete = read_laws(r, root, s, balls_complete);
    read_output(r, root, s, balls_complete, bonds_complete);
    if (balls_complete) read_schedule(r, root, s, boundaries);
    if (balls_complete && walls_complete && !run.allow_initial_overlap) check_initial_overlaps(r, s.world, sources);
    r.finish();
    s.key_units = r.units();

    s.steps = run.steps.value_or(0);   // from run.duration once the time step is known (drivers/run.hpp)
    s.duration = run.duration;
    return s;
}

// "KEY=VALUE" -> the key and the value as a TOML node; problems into `problems`.
std::optional<std::pair<std::string, toml::table>> override_of(const std::string& arg, std::vector<Problem>& problems)
{
    const auto eq = arg.find('=');
    if (eq == std::string::npos || eq == 0) {
        problems.push_back({"--set", quoted_text(arg), "must be KEY=VALUE (a key path as in messages, a TOML value)"});
        return std::nullopt;
    }
    const std::string key = arg.substr(0, eq);
    try {
        return std::pair{key, toml::parse("value = " + arg.substr(eq + 1))};
    } catch (const toml::parse_error&) {
        problems.push_back({"--set " + key, quoted_text(arg.substr(eq + 1)),
                            "must be one TOML value: a number, true/false, \"text\" in quotes, [a, b], { k = v }"});
        return std::nullopt;
    }
}

}  // namespace

Scene parse_scene(const std::string& text, const std::string& path, const std::vector<std::string>& overrides)
{
    toml::table root = parse_toml(text, path);
    if (overrides.empty()) return scene_of(root, text, path);
    std::vector<Problem> problems;
    std::string listed;
    for (const std::string& arg : overrides) {
        listed += (listed.empty() ? "" : " ") + arg;
        auto o = override_of(arg, problems);
        if (!o) continue;
        const toml::node& value = *o->second.get("value");
        if (std::string why = set_at(root, o->first, value, true); !why.empty())
            problems.push_back({"--set " + o->first, node_text(value), why});
    }
    if (!problems.empty()) throw InputError(path, problems);
    std::ostringstream applied;
    applied << "# " << path << " with asphalt-dem --set " << listed << "\n" << root << "\n";
    try {
        Scene s = scene_of(root, applied.str(), path);
        s.overrides = overrides;
        return s;
    } catch (const InputError& e) {   // a problem at an overridden key is the override's
        std::vector<Problem> named = e.problems();
        for (Problem& q : named)
            for (const std::string& arg : overrides)
                if (const std::string key = arg.substr(0, arg.find('=')); q.field == key)
                    q.field = "--set " + key;
        throw InputError(path, named);
    }
}

std::string join_overrides(const std::vector<std::string>& overrides)
{
    std::string out;
    for (const std::string& o : overrides) out += (out.empty() ? "" : "\n") + o;
    return out;
}

Scene read_scene(const std::string& path, const std::vector<std::string>& overrides)
{
    return parse_scene(read_input_file(path), path, overrides);
}

}  // namespace adem

namespace adem {

std::string scene_reference()
{
    return R"(Scene file reference (TOML). SI units. Unknown keys are errors, and so are keys a table
ignores in the mode it is in (axis/below/above beside ids, any key beside bonds.law = "none").
Limits, checked before anything is built: an integer key holds at most 2147483647 (steps
10000000000, seeds 2^63 - 1); a run at most 1e10 steps (run.steps, or run.duration / dt), a
[[test]] at most 1e8 (checked once the specimen's dt is known, before any test runs); a
scene at most 2e6 balls (about 4 kB each, measured: about 8 GB), counted before they are made
(a [specimen]: an upper bound, each grading interval filled with its smallest size). Names
that become file names (scene.name, output.stem, [[test]] name) are one file name: non-empty,
at most 200 bytes (output.stem + "_" + test name too), not "." or "..", without '/', '\',
':', NUL or control characters. `run --set KEY=VALUE` changes any key (path as in messages).

[scene]            name (string, required: output file stem), description, time_scale [-] (default 1):
                   declares the time scaling the scene's own constants carry (simulated times are
                   laboratory times x time_scale, viscosities scaled alike); the program scales nothing
                   by it, figures state the laboratory equivalent
[run]              steps (int >= 1) | duration [s]     -- exactly one
                   dt [s] | dt_safety [-]              -- exactly one; dt_safety x estimated limit (theory.md §7.3),
                                                          <= 1 unless allow_unstable_dt
                   seed (int, strength draws), local_damping alpha_d in [0, 1) (default 0),
                   gravity [m/s^2] (default [0, 0, 0]), allow_unstable_dt (default false: refuse dt above
                   the estimated limit), threads (default 1; results do not depend on it), skin [m]
                   (neighbour list; default 0.1 x smallest radius), energy_check_every (steps, default 100;
                   0 = off; a run stops when E_kin + E_stored exceeds 1e4 x (initial energy + all work done)),
                   allow_initial_overlap (default false: two balls, or a ball and a wall, overlapping by more
                   than 5 % of the smaller radius at the start are refused)
[materials.NAME]   density [kg/m^3], contact_modulus E_c [Pa] (k_n = 4 R E_c, seed Eq. 1),
                   stiffness_ratio n = k_n/k_s [-] (seed Eq. 3), friction f [-]
[[balls]]          position [m], radius [m], material, velocity [m/s], spin [rad/s], fixed (motion
                   prescribed), force [N], moment [N m] (constant applied loads)
[[generate]]       kind = "hcp": material, radius, box_min, box_max [m] (touching, inside the box)
                   kind = "fcc": material, radius, lattice_constant [m], cells [nx, ny, nz], origin [m]
                   kind = "chain": material, radius, count (>= 2), origin [m] (touching, along +x)
                   Balls are numbered in the order they are listed and generated, [[balls]] first.
[[boundary]]       ids = [..] | axis = "x"|"y"|"z" (not both) with below / above [m] measured from the lowest /
                   highest centre; sets fixed, velocity, spin, force, moment on the selection
[[walls]]          kind = "plane": name, point [m], normal (towards the balls), velocity [m/s],
                   stiffness_n, stiffness_s [N/m] (absent = rigid), friction f_w
                   kind = "cylinder": name, point, axis, radius [m] (balls inside), velocity,
                   stiffness_n, stiffness_s, friction
[[schedule]]       timed changes: at [s] (>= 0; applies at the first step boundary t^n >= at, between
                   steps), boundary = i (the balls [[boundary]] entry i selects) | wall = "NAME" or i
                   (a wall by name or index) -- exactly one; velocity [m/s], spin [rad/s] (prescribed
                   balls; walls: velocity, which turns a servo off), force [N], moment [N m] (applied
                   loads of any ball), stress [Pa] (a servo wall's new target). Entries are sorted by
                   at (equal times keep file order).
[start]            specimen = "FILE": start from a specimen a [specimen] scene saved (STEM_specimen.h5;
                   a path from the working directory) instead of [materials], [[balls]], [[generate]],
                   [[walls]], [[boundary]], [contacts], [bonds]: its balls, bonds, laws and walls
                   ("bottom_platen", "top_platen", and "mould" unless it was removed) come from the
                   file. [run] takes steps | duration; dt or dt_safety are optional (default: the
                   specimen's rule, dt_safety x the estimate at every rebuild).
[[servo]]          a plane wall whose velocity along its normal holds a stress (the creep test's servo,
                   lab/lab_tests.hpp): wall = "NAME" | i, stress [Pa] (target from the start,
                   compression positive), max_speed [m/s], gain (in (0, 1), default 0.5), area [m^2]
                   (the stress is the normal force over it; default the specimen's initial
                   cross-section), ramp_time [s] ([[schedule]] stress changes are reached linearly over
                   it, default 0). History: servo.NAME.stress, servo.NAME.target_stress [Pa].
[contacts]         ball_ball = "linear" | "burgers" | "none"; ball_wall = "linear" | "none" (default
                   linear when there are walls). "none" switches detection off: no cost.
                   shear_carry = "rotate" (default: the stored shear force of a linear contact turns
                   with the pair, exact, theory.md §0.4) | "project" (projected onto the new plane, as
                   LAMMPS: cheaper, not objective; benchmarks/speed_accuracy.md measures the trade;
                   in a [specimen] scene it applies to the [[test]]s, the specimen is made exact)
[contacts.burgers] Burger's point contact (theory.md §5; required with ball_ball = "burgers"):
                   per-contact normal channel k_maxwell K_m [N/m], c_maxwell C_m [N s/m], k_kelvin K_k
                   [N/m], c_kelvin C_k [N s/m]; shear_ratio n_b [-] (shear constants = normal / n_b);
                   friction = min of the two balls' f. Active while the balls overlap, no tension.
[bonds]            law = "parallel_bond" | "burgers_bond" | "none" (no other key)
                   parallel_bond: modulus E_bar [Pa] (seed Eq. 2), stiffness_ratio n_bar [-] (seed Eq. 4)
                   burgers_bond (theory.md §6): the mastic's maxwell_modulus E1 [Pa], maxwell_viscosity
                   eta1 [Pa s], kelvin_modulus E2 [Pa], kelvin_viscosity eta2 [Pa s] (per-area fibres
                   k = E/(R_a+R_b), c = eta/(R_a+R_b)), or instead per-contact constants of the normal
                   channel as PFC prints them: contact_k_maxwell K_m [N/m], contact_c_maxwell C_m
                   [N s/m], contact_k_kelvin K_k [N/m], contact_c_kelvin C_k [N s/m] (fibres k = K/A
                   over the bond's disk: every bond gets this normal channel, whatever its size); one
                   whole set of four, never the two; stiffness_ratio n_b [-] for springs and dashpots
                   both: radius_multiplier lambda in (0, 1] (R_bar = lambda min(R_a, R_b), seed Eq. 5),
                   coupling = "bond_and_contact" (default: the ball-ball contact law acts beside the
                   bond) | "bond_only" (the bond alone until it breaks, as a PFC contact model that
                   replaces the linear one; theory.md §6.3),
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
                   snapshot_every (steps; 0 = first and last only; each [[test]] too), track_balls = [ids],
                   track_bonds = [[a, b], ...]
)";
}

}  // namespace adem
