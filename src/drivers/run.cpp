#include "drivers/run.hpp"

#include "core/progress.hpp"
#include "engine/step.hpp"
#include "io/checkpoint.hpp"
#include "io/output_files.hpp"
#include "io/toml_reader.hpp"
#include "core/provenance.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <type_traits>
#include <unistd.h>

namespace adem {

namespace {

void add_vector(std::vector<HistoryColumn>& c, const std::string& name, const std::string& unit,
                const std::string& meaning)
{
    for (const char* axis : {"_x", "_y", "_z"}) c.push_back({name + axis, unit, meaning + ", global " + (axis + 1)});
}
void put(std::vector<double>& row, const Vec3& v) { row.insert(row.end(), {v.x(), v.y(), v.z()}); }

// The loads and rim stresses of the intact bond (a, b), whatever its law; false when broken.
bool find_bond(const World& w, BallId a, BallId b, BondLoads& loads, double& sigma_max, double& tau_max)
{
    bool found = false;
    for_each_bond_set(w, [&](const auto& set) {
        using Law = typename LawOf<typename std::decay_t<decltype(set)>::value_type>::type;
        auto it = std::lower_bound(set.begin(), set.end(), std::pair(a, b),
                                   [](const auto& x, const auto& key) { return std::pair(x.a, x.b) < key; });
        if (found || it == set.end() || it->a != a || it->b != b) return;
        found = true;
        loads = Law::loads(it->state);
        sigma_max = Law::sigma_max(it->params, it->state);
        tau_max = Law::tau_max(it->params, it->state);
    });
    return found;
}

std::string bond_name(BallId a, BallId b) { return "bond." + std::to_string(a) + "-" + std::to_string(b); }

}  // namespace

std::vector<HistoryColumn> history_columns(const Scene& s)
{
    std::vector<HistoryColumn> c = {
        {"time", "s", "simulated time t^n"},
        {"step", "-", "step n"},
        {"kinetic_energy", "J", "kinetic energy of the free balls and clumps at t^n (theory.md §17.1)"},
        {"stored_energy", "J", "energy stored in the contact and bond springs (theory.md §17.1)"},
        {"work_in", "J", "net work done on the balls by walls, prescribed balls, applied loads and gravity since "
                         "the start (theory.md §17.2)"},
        {"damping_work", "J", "work removed by local damping since the start (theory.md §7.4)"},
        {"contacts_active", "-", "contacts whose bodies touch"},
        {"bonds_intact", "-", "bonds still intact"},
        {"bonds_broken", "-", "bonds broken so far"}};
    for (const Wall& wall : s.world.walls) {
        add_vector(c, "wall." + wall.name + ".force", "N", "force the balls exert on wall " + wall.name);
        add_vector(c, "wall." + wall.name + ".position", "m", "reference point of wall " + wall.name);
    }
    for (const WallServo& servo : s.servos) {
        const std::string n = "servo." + s.world.walls[servo.wall].name;
        c.push_back({n + ".stress", "Pa", "normal force of the balls on the servo wall over its area, compression positive"});
        c.push_back({n + ".target_stress", "Pa", "the target stress of the servo now, along its ramp ([[servo]], [[schedule]] stress)"});
    }
    for (BallId i : s.output.track_balls) {
        const std::string b = "ball." + std::to_string(i);
        add_vector(c, b + ".position", "m", "centre of ball " + std::to_string(i));
        add_vector(c, b + ".velocity", "m/s", "velocity v^n of ball " + std::to_string(i));
        add_vector(c, b + ".spin", "rad/s", "angular velocity omega^n of ball " + std::to_string(i));
        add_vector(c, b + ".rotation", "rad", "rotation vector (angle times axis) of ball " + std::to_string(i) +
                                                  "'s orientation, body to global frame");
        add_vector(c, b + ".force", "N", "contact and bond force on ball " + std::to_string(i));
        add_vector(c, b + ".moment", "N m", "contact and bond moment on ball " + std::to_string(i) + " about its centre");
    }
    for (auto [a, b] : s.output.track_bonds) {
        const std::string n = bond_name(a, b);
        const std::string on_a = " on ball " + std::to_string(a);
        c.push_back({n + ".force_n", "N", "normal force" + on_a + ", compression positive; 0 once broken"});
        add_vector(c, n + ".force_s", "N", "shear force" + on_a);
        c.push_back({n + ".moment_n", "N m", "twisting moment" + on_a + " about the normal (a to b)"});
        add_vector(c, n + ".moment_s", "N m", "bending moment" + on_a);
        c.push_back({n + ".sigma_max", "Pa", "largest tensile rim stress (seed Eq. 6), tension positive"});
        c.push_back({n + ".tau_max", "Pa", "largest shear rim stress (seed Eq. 7)"});
        c.push_back({n + ".intact", "-", "1 intact, 0 broken"});
    }
    return c;
}

std::vector<double> history_row(const Scene& s, const World& w)
{
    const Energies e = energies(w);
    std::size_t active = 0;
    for (const auto& c : w.contacts) active += !c.state.normal.isZero();
    for (const auto& c : w.burgers_contacts) active += !c.state.normal_dir.isZero();
    for (const auto& c : w.wall_contacts) active += !c.state.normal.isZero();
    std::vector<double> row = {w.time,
                               static_cast<double>(w.step),
                               e.kinetic,
                               e.stored,
                               w.energy.work_in,
                               w.energy.damping,
                               static_cast<double>(active),
                               static_cast<double>(w.bond_count()),
                               static_cast<double>(w.breakages.size())};
    for (const Wall& wall : w.walls) {
        put(row, wall.force);
        put(row, wall.point);
    }
    for (const WallServo& servo : s.servos)
        row.insert(row.end(), {wall_stress(w, servo), servo_target(servo, w.time, 0.0)});
    for (BallId i : s.output.track_balls) {
        const Ball& b = w.balls[i];
        const Eigen::AngleAxisd aa(b.orientation);
        put(row, b.position);
        put(row, synchronous_velocity(w, i));   // v^n (theory.md §7.1)
        put(row, synchronous_spin(w, i));
        put(row, Vec3(aa.angle() * aa.axis()));
        put(row, w.force[i]);
        put(row, w.moment[i]);
    }
    for (auto [a, b] : s.output.track_bonds) {
        BondLoads l;
        double sigma_max = 0.0, tau_max = 0.0;
        if (!find_bond(w, a, b, l, sigma_max, tau_max)) {
            row.insert(row.end(), 11, 0.0);   // broken: zero loads, intact = 0
            continue;
        }
        row.push_back(l.force_n);
        put(row, l.force_s);
        row.push_back(l.moment_n);
        put(row, l.moment_s);
        row.push_back(sigma_max);
        row.push_back(tau_max);
        row.push_back(1.0);
    }
    return row;
}

std::filesystem::path checkpoint_path(const Scene& s, const RunOptions& options)
{
    const std::filesystem::path dir = options.output_directory.empty() ? s.output.directory : options.output_directory;
    return output_file(dir, s.output.stem + "_checkpoint.h5", "output.stem");
}

namespace {

// Every leaf of a TOML table by key path ("run.steps", "balls[1].radius"); arrays of
// values are one leaf.
void flatten(const toml::table& t, const std::string& path, std::map<std::string, std::string>& out)
{
    for (const auto& [key, node] : t) {
        const std::string p = path.empty() ? std::string(key.str()) : path + "." + std::string(key.str());
        if (const toml::table* sub = node.as_table()) {
            flatten(*sub, p, out);
        } else if (const toml::array* a = node.as_array(); a && !a->empty() && a->is_array_of_tables()) {
            for (std::size_t i = 0; i < a->size(); ++i) flatten(*a->get(i)->as_table(), p + "[" + std::to_string(i) + "]", out);
        } else {
            out[p] = node_text(node);
        }
    }
}

// The [[schedule]] entries applied before the restart time (theory.md §5.2: a change at
// `at` applies at the first step boundary t^n >= at), as text, in order.
std::vector<std::map<std::string, std::string>> past_schedule(const toml::table& root, double restart_time, double dt)
{
    std::vector<std::map<std::string, std::string>> out;
    if (const toml::array* a = root["schedule"].as_array())
        for (const toml::node& entry : *a)
            if (const toml::table* t = entry.as_table())
                if (application_time((*t)["at"].value_or(0.0), dt) < restart_time - 0.5 * dt)
                    flatten(*t, "", out.emplace_back());
    return out;
}

// A restart may change what follows the checkpoint only: run.steps, run.duration, the
// output cadence and [[schedule]] entries not yet applied. Returns those changes as
// "key: old -> new"; InputError naming the first other key that differs.
std::vector<std::string> changed_tail(const std::string& saved, const Scene& s, const World& w,
                                      std::int64_t step, const std::filesystem::path& file)
{
    const toml::table before = parse_toml(saved, file.string() + " (its scene)");
    const toml::table now = parse_toml(s.text, s.path);
    std::map<std::string, std::string> a, b;
    flatten(before, "", a);
    flatten(now, "", b);
    auto is_tail = [](const std::string& key) {
        return key == "run.steps" || key == "run.duration" || key == "output.history_every"
               || key == "output.snapshot_every" || key.rfind("schedule[", 0) == 0;
    };
    const std::string rule = "the checkpoint " + file.string() + " was made from another scene text, and this "
                             "changes the run before it (step " + std::to_string(step)
                             + "): a restart may change only run.steps, run.duration, output.history_every, "
                               "output.snapshot_every and [[schedule]] entries not yet applied";
    std::vector<std::string> changes;
    std::set<std::string> keys;
    for (const auto& [k, v] : a) keys.insert(k);
    for (const auto& [k, v] : b) keys.insert(k);
    for (const std::string& k : keys) {
        const std::string old_value = a.contains(k) ? a[k] : "(none)", new_value = b.contains(k) ? b[k] : "(none)";
        if (old_value == new_value) continue;
        if (!is_tail(k)) throw InputError(s.path, {{k, new_value + " (checkpoint: " + old_value + ")", rule}});
        changes.push_back(k + ": " + old_value + " -> " + new_value);
    }
    if (past_schedule(before, w.time, w.settings.dt) != past_schedule(now, w.time, w.settings.dt))
        throw InputError(s.path, {{"schedule", "an entry applied before the checkpoint differs", rule}});
    return changes;
}

// Replaces the scene's World by the one saved in `file` and returns where the run stood.
CheckpointInfo::RunProgress restore_run(Scene& s, const std::filesystem::path& file,
                                        std::vector<std::string>& scene_changes)
{
    CheckpointInfo info;
    auto refuse = [&](const std::string& value, const std::string& allowed) {
        throw InputError(file.string(), {{"restart", value, allowed}});
    };
    World w;
    try {
        w = load_checkpoint(file, &info);
    } catch (const CheckpointError& e) {   // unreadable or damaged: bad input, never a restart with other numbers
        refuse("", e.what());
    }
    if (info.version != program_version() || info.commit != build_commit())
        std::cerr << "warning: " << file.string() << " was written by asphalt-dem " << info.version << " (commit "
                  << info.commit << "), this is " << program_version() << " (commit " << build_commit()
                  << "): the same checkpoint format, but the continued run is that of this build\n";
    if (!info.progress) refuse("a checkpoint without /run", "a checkpoint written by `asphalt-dem run --checkpoint-every`");
    CheckpointInfo::RunProgress p = std::move(*info.progress);
    if (info.scene != s.text) scene_changes = changed_tail(info.scene, s, w, p.step, file);
    std::vector<std::string> names;
    for (const auto& c : history_columns(s)) names.push_back(c.name);
    if (p.history_columns != names) refuse("other history columns", "the columns of this scene's history");
    s.steps = steps_of(s, w.settings.dt);
    if (p.step >= s.steps || p.schedule_next > s.schedule.changes.size())
        refuse("step " + std::to_string(p.step), "a step before the scene's last, " + std::to_string(s.steps));
    s.world = std::move(w);
    s.schedule.next = p.schedule_next;
    for (std::size_t j = 0; j < s.schedule.next; ++j) retarget(s.servos, s.schedule.changes[j], s.world.settings.dt);
    return p;
}

}  // namespace

std::int64_t steps_of(const Scene& s, double dt)
{
    if (!s.duration) return s.steps;
    const double n = std::ceil(*s.duration / dt - 1e-9);   // compared as a double: no narrowing before the check
    if (!(n <= static_cast<double>(max_run_steps)))
        throw InputError(s.path, {{"run.duration", format_number(*s.duration),
                                   "at dt = " + format_number(dt) + " s makes " + format_number(n) + " steps; at most "
                                       + format_number(static_cast<double>(max_run_steps)) + " (run.steps or run.duration / dt) [s]"}});
    return static_cast<std::int64_t>(n);
}

bool records_history(const Scene& s, std::int64_t k) { return k % s.output.history_every == 0 || k == s.steps; }

void step_scene(Scene& s, std::int64_t first, const std::function<void(std::int64_t)>& after_step)
{
    for (std::int64_t k = first; k <= s.steps; ++k) {
        const std::size_t before = s.schedule.next;
        apply_due(s.schedule, s.world);   // changes due at t^{k-1}: motion over the coming step
        for (std::size_t j = before; j < s.schedule.next; ++j) retarget(s.servos, s.schedule.changes[j], s.world.settings.dt);
        for (const WallServo& servo : s.servos) drive_servo(s.world, servo);   // servo walls' motion over it
        advance(s.world);
        after_step(k);
    }
}

void prepare_scene(Scene& s)
{
    try {
        prepare(s.world);
    } catch (const NoTimeStepEstimate&) {
        throw InputError(s.path, {{"run.dt_safety", format_number(s.world.settings.dt_safety),
                                   "no ball moves or has a spring, so there is no estimate: give run.dt [s]"}});
    }
    s.steps = steps_of(s, s.world.settings.dt);
}

RunSummary run_scene(Scene& s, const RunOptions& options)
{
    using clock = std::chrono::steady_clock;
    std::optional<CheckpointInfo::RunProgress> resumed;
    std::vector<std::string> scene_changes;   // a restart's changed tail
    if (!options.restart.empty()) resumed = restore_run(s, options.restart, scene_changes);   // saved prepared
    World& w = s.world;
    if (!resumed) prepare_scene(s);
    if (options.verbose)
        std::cout << "scene " << s.name << ": " << w.balls.size() << " balls, " << w.bond_count() << " bonds, "
                  << w.walls.size() << " walls, " << s.steps << " steps of dt = " << w.settings.dt << " s\n";
    RunSummary summary;
    summary.dt = w.settings.dt;
    summary.dt_estimate = estimate_critical_time_step(w).dt;

    const std::filesystem::path dir = options.output_directory.empty() ? s.output.directory : options.output_directory;
    std::map<std::string, std::string> provenance = {
        {"scene_path", s.path}, {"scene_name", s.name}, {"seed", std::to_string(s.seed)}};
    if (!s.overrides.empty()) provenance["overrides"] = join_overrides(s.overrides);
    if (resumed) {
        provenance["restarted_from"] = options.restart.string();
        provenance["restart_step"] = std::to_string(resumed->step);
        std::string changes;
        for (const std::string& c : scene_changes) changes += (changes.empty() ? "" : "; ") + c;
        if (!changes.empty()) provenance["restart_scene_changes"] = changes;
    }
    const OutputLock lock(dir, s.output.stem);
    ResultWriter writer(dir, s.output.stem, s.text, provenance);

    const std::vector<HistoryColumn> columns = history_columns(s);
    if (resumed) {   // the history rows stay beside the checkpoint they were saved with
        writer.keep_history_in(options.restart.parent_path() / resumed->history_file);
        writer.resume(options.restart, *resumed);
    } else if (options.checkpoint_every > 0) {
        writer.keep_history_in(output_file(dir, s.output.stem + "_checkpoint.history", "output.stem"));
    }
    writer.begin_history(columns);
    if (!resumed) {
        writer.add_history_row(history_row(s, w));
        writer.add_snapshot(snapshot_of(w));
    }
    const std::int64_t first = resumed ? resumed->step + 1 : 1;

    const auto start = clock::now();
    ProgressLine progress(options.progress ? &std::cerr : nullptr, "run", first - 1);
    step_scene(s, first, [&](std::int64_t k) {
        if (records_history(s, k)) writer.add_history_row(history_row(s, w));
        if ((s.output.snapshot_every > 0 && k % s.output.snapshot_every == 0) || k == s.steps)
            writer.add_snapshot(snapshot_of(w));
        if (options.checkpoint_every > 0 && k % options.checkpoint_every == 0 && k < s.steps) {
            CheckpointInfo info{s.text, s.seed, "asphalt-dem run " + s.path + ", after step " + std::to_string(k), {}};
            info.progress = CheckpointInfo::RunProgress{k, s.schedule.next, {}, {}, 0, {}};
            for (const auto& c : columns) info.progress->history_columns.push_back(c.name);
            writer.save_checkpoint(w, checkpoint_path(s, options), info);
            run_files::checkpoint(checkpoint_path(s, options), k);
        }
        progress.update(k, s.steps, w.time, static_cast<double>(k - first + 1) / static_cast<double>(s.steps - first + 1));
    });
    progress.clear();
    writer.finish(w.breakages);
    summary.wall_seconds = std::chrono::duration<double>(clock::now() - start).count();
    summary.steps = s.steps;
    summary.simulated_time = w.time;
    summary.h5 = writer.h5_path();
    summary.csv = writer.csv_path();
    summary.xdmf = writer.xdmf_path();
    return summary;
}

}  // namespace adem
