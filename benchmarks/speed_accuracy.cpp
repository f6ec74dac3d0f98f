// benchmarks/speed_accuracy.cpp -- what each speed-up trick costs in accuracy on the default
// specimen test (paper/scenes/dense_graded.toml: Burger's-bonded specimen, uniaxial
// loading/unloading, then creep).
//
//   speed_accuracy [--quick] [--scene FILE] [--work DIR] [--report FILE.md]
//
// One specimen per mould size (and seed) is packed and bonded once, through the study
// machinery (drivers/study.hpp sets the key paths; drivers/lab_run.hpp makes or reuses the specimen
// checkpoint by fingerprint). Every trick then starts from a copy of that same prepared
// World and changes only the tests:
//   dt fraction    Settings::dt_safety with dt_follows_estimate (dt = f x the estimate at every rebuild)
//   density x s    every ball's mass and inertia x s (the specimen was packed at x 1);
//                  the stable dt grows as sqrt(s)
//   rate x s       strain rate x s, creep ramp and hold / s; viscosities unchanged
//   Burger's x s   viscosities / s, strain rate x s, creep ramp and hold / s: the same
//                  quasi-static response if inertia is negligible (dimensional analysis)
//   particles      mould diameter = height = D; "error" against the largest mould
//   shear carry    linear contacts carry F_s by projection instead of rotation (theory.md §0.4)
// The reference: dt fraction 0.1, nothing scaled. The tricks run at the scene's
// dt fraction (0.8), so their errors include its dt error (the "x 1" row).
// Records are taken every ~T/(1000 dt) steps in every run, so all see the same sampling.
// Cost: steps and the process CPU time of the two tests (one thread); wall time is printed
// too but means little on a shared machine.
// --quick: a 30 mm specimen, short tests, and checks (exit 1 when one fails).
#include "engine/step.hpp"
#include "io/checkpoint.hpp"
#include "drivers/lab_run.hpp"
#include "io/plots.hpp"
#include "io/scene.hpp"
#include "drivers/study.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#ifndef ADEM_SOURCE_DIR
#define ADEM_SOURCE_DIR "."
#endif

namespace fs = std::filesystem;
using namespace adem;

namespace {

struct Options {
    bool quick = false;
    fs::path scene = fs::path(ADEM_SOURCE_DIR) / "paper" / "scenes" / "dense_graded.toml";
    fs::path work = "speed_accuracy_work";
    fs::path report;   // default: WORK/speed_accuracy.md
};

// What a variant changes in the tests of a prepared specimen.
struct Tweak {
    double dt_safety = 0.8;
    double density = 1.0;   // mass factor
    double rate = 1.0;      // loading-rate factor, viscosities unchanged
    double burgers = 1.0;   // Burger's time factor: viscosities / s, rates x s
    bool projected = false; // linear contacts carry F_s by projection (theory.md §0.4)
};

struct Outcome {
    std::int64_t steps = 0;   // both tests
    double seconds = 0.0;     // wall time of both tests
    double cpu = 0.0;         // process CPU time of both tests (one thread) [s]
    double dt = 0.0;          // at the start of the uniaxial test [s]
    double peak = 0.0, youngs = 0.0, creep = 0.0, kinetic_to_work = 0.0;
    double creep_rms_error = 0.0;
    std::size_t broken = 0;
};

struct Row {
    std::string trick, setting;
    double x = 0.0;          // the setting as a number
    Outcome out;
    const Outcome* ref = nullptr;
    bool is_reference = false;
};

struct Specimen {
    double diameter = 0.0;
    std::uint64_t seed = 0;
    Scene scene;   // its tests are the scene's
    World world;   // prepared, not yet run
};

double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

// The one-minute load average (Linux /proc/loadavg), or -1 where there is none.
double load_average()
{
    std::ifstream in("/proc/loadavg");
    double one = -1.0;
    in >> one;
    return in ? one : -1.0;
}

double rel(double x, double ref) { return ref != 0.0 ? (x - ref) / ref : 0.0; }

// Scenes of a temporary study of `scene` (drivers/study.hpp sets and validates the keys).
std::vector<StudyVariant> study_variants(const Options& o, const std::string& name, const std::string& parameter,
                                         const std::string& values, const std::string& seeds, const std::string& quick_set,
                                         bool apply_quick)
{
    fs::create_directories(o.work);
    const fs::path file = o.work / (name + ".toml");
    {
        std::ofstream out(file);
        out << "[study]\nname = \"" << name << "\"\nscene = \"" << fs::absolute(o.scene).string() << "\"\n"
            << "parameter = " << parameter << "\nvalues = " << values << "\nseeds = " << seeds << "\n";
        if (!quick_set.empty()) out << "quick = { set = " << quick_set << " }\n";
    }
    return read_study(file.string(), apply_quick).variants;
}

// Makes (or reuses, by fingerprint) the variant's specimen; returns it loaded.
Specimen make_specimen(const Options& o, const StudyVariant& v, double diameter)
{
    Specimen sp;
    sp.diameter = diameter;
    sp.seed = v.seed;
    sp.scene = v.scene;
    Scene s = v.scene;
    s.tests.clear();   // the specimen only
    char tag[64];
    std::snprintf(tag, sizeof tag, "D%02.0fmm_phi%.0f_seed%llu%s", diameter * 1e3, 100.0 * v.scene.specimen->packing.solid_fraction,
                  static_cast<unsigned long long>(v.seed), o.quick ? "_quick" : "");
    const fs::path dir = o.work / "specimens";
    s.specimen_file = (dir / (std::string(tag) + ".h5")).string();
    s.output.stem = tag;
    RunOptions ro;
    ro.output_directory = dir;
    const auto start = std::chrono::steady_clock::now();
    const LabRunSummary r = run_lab_scene(s, ro);
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    sp.world = load_checkpoint(r.specimen);
    std::cout << "specimen " << tag << ": " << sp.world.balls.size() << " balls, " << sp.world.bond_count()
              << " bonds, " << (r.specimen_reused ? "reused" : "made in " + std::to_string(secs) + " s") << std::endl;
    return sp;
}

template <class Law>
void scale_viscosities(std::vector<BallPair<Law>>& set, double factor)
{
    for (auto& p : set)
        for (BurgersChannel::Params* c : {&p.params.normal, &p.params.shear, &p.params.twist, &p.params.bending}) {
            c->c_maxwell *= factor;
            c->c_kelvin *= factor;
        }
}

void scale_contact_viscosities(World& w, double factor)
{
    for (BurgersChannel::Params* c : {&w.burgers_contact.normal}) {
        c->c_maxwell *= factor;
        c->c_kelvin *= factor;
    }
    for (auto& p : w.burgers_contacts)
        for (BurgersChannel::Params* c : {&p.params.normal, &p.params.shear}) {
            c->c_maxwell *= factor;
            c->c_kelvin *= factor;
        }
}

// A copy of the specimen with the tweak applied, prepared (dt known).
World tweaked(const Specimen& sp, const Tweak& t)
{
    World w = sp.world;
    w.settings.local_damping = sp.scene.world.settings.local_damping;
    w.settings.threads = 1;
    w.settings.dt_safety = t.dt_safety;   // dt = this x the estimate at every rebuild
    w.settings.dt_follows_estimate = true;
    w.settings.shear_projected = t.projected;
    for (Ball& b : w.balls) {
        b.mass *= t.density;
        b.inertia *= t.density;
    }
    for (Clump& c : w.clumps) {
        c.mass *= t.density;
        c.body_inertia *= t.density;
    }
    scale_viscosities(w.burgers_bonds, 1.0 / t.burgers);
    scale_contact_viscosities(w, 1.0 / t.burgers);
    prepare(w);
    return w;
}

int record_every(double duration, double dt) { return std::max(1, static_cast<int>(duration / (1000.0 * dt))); }

Outcome run_tests(const Specimen& sp, const Tweak& t)
{
    const LabTest* uni = nullptr;
    const LabTest* creep = nullptr;
    for (const LabTest& x : sp.scene.tests) {
        if (x.kind == LabTest::Kind::uniaxial && !uni) uni = &x;
        if (x.kind == LabTest::Kind::creep && !creep) creep = &x;
    }
    if (!uni || !creep) throw std::runtime_error("the scene needs a uniaxial and a creep test");
    const double time_factor = t.rate * t.burgers;   // test times / this
    Outcome out;
    {
        World w = tweaked(sp, t);
        UniaxialSpec u = uni->uniaxial;
        u.strain_rate *= time_factor;
        out.dt = w.settings.dt;
        u.record_every = record_every((u.unload ? 2.0 : 1.0) * u.target_strain / u.strain_rate, w.settings.dt);
        const double c0 = cpu_seconds();
        const UniaxialResult r = run_uniaxial(w, u);
        out.cpu += cpu_seconds() - c0;
        out.steps += r.steps;
        out.seconds += r.seconds;
        out.peak = r.peak_stress;
        out.youngs = r.youngs_modulus;
        out.kinetic_to_work = r.max_kinetic_to_work;
        out.broken += r.broken_tension + r.broken_shear;
    }
    {
        World w = tweaked(sp, t);
        CreepSpec c = creep->creep;
        c.ramp_time /= time_factor;
        c.duration /= time_factor;
        if (c.max_speed > 0.0) c.max_speed *= time_factor;
        c.record_every = record_every(c.ramp_time + c.duration, w.settings.dt);
        const double c0 = cpu_seconds();
        const CreepResult r = run_creep(w, c);
        out.cpu += cpu_seconds() - c0;
        out.steps += r.steps;
        out.seconds += r.seconds;
        out.creep = r.strain_at_end;
        out.creep_rms_error = r.rms_stress_error;
        out.broken += r.broken_tension + r.broken_shear;
    }
    return out;
}

Row measure(const std::string& trick, const std::string& setting, double x, const Specimen& sp, const Tweak& t)
{
    std::cout << trick << " " << setting << ": " << std::flush;
    Row r{trick, setting, x, run_tests(sp, t)};
    std::cout << r.out.steps << " steps, " << r.out.seconds << " s wall, " << r.out.cpu << " s CPU, dt " << r.out.dt << " s, peak " << r.out.peak
              << " Pa, E " << r.out.youngs << " Pa, creep " << r.out.creep << ", Ekin/W " << r.out.kinetic_to_work
              << std::endl;
    return r;
}

std::string fmt(const char* f, double x)
{
    char b[64];
    std::snprintf(b, sizeof b, f, x);
    return b;
}

std::string pct(double e) { return fmt("%+.2f %%", 100.0 * e); }

double worst(const Row& r)
{
    return std::max({std::abs(rel(r.out.peak, r.ref->peak)), std::abs(rel(r.out.youngs, r.ref->youngs)),
                     std::abs(rel(r.out.creep, r.ref->creep))});
}

void plot_pareto(const fs::path& png, const std::vector<Row>& rows, const std::string& title)
{
    PlotSpec p;
    p.title = title;
    p.x_label = "CPU seconds of both tests, one thread [s]";
    p.y_label = "worst |relative error| of peak stress, E, creep strain [-]";
    p.log_x = p.log_y = true;
    std::vector<std::string> tricks;
    for (const Row& r : rows)
        if (!r.is_reference && std::find(tricks.begin(), tricks.end(), r.trick) == tricks.end()) tricks.push_back(r.trick);
    for (const std::string& t : tricks) {
        PlotSeries s{t == "particles" ? "particles (error against the 60 mm mould)" : t, {}, "linespoints pointsize 1.5"};
        for (const Row& r : rows)
            if (r.trick == t && !r.is_reference && r.out.cpu > 0.0)
                s.points.emplace_back(r.out.cpu, std::max(worst(r), 1e-5));
        p.series.push_back(s);
    }
    for (const Row& r : rows)
        if (r.is_reference && r.trick == "reference") {
            PlotSeries s{"reference (" + r.setting + "; error 0, drawn at the floor)", {}, "points pointtype 7 pointsize 2"};
            s.points.emplace_back(r.out.cpu, 1e-5);
            p.series.push_back(s);
            break;
        }
    if (!plot_lines(png, p)) std::cerr << "no figure " << png.string() << ": no setting measured a CPU time\n";
}

// The cheapest (fewest steps) setting of a trick whose worst error is below `bound`.
const Row* cheapest_within(const std::vector<Row>& rows, const std::string& trick, double bound)
{
    const Row* best = nullptr;
    for (const Row& r : rows)
        if (r.trick == trick && !r.is_reference && worst(r) < bound && (!best || r.out.steps < best->out.steps)) best = &r;
    return best;
}

int run(const Options& o)
{
    const auto start = std::chrono::steady_clock::now();
    const double load_at_start = load_average();
    const std::string quick_set =
        "{ \"specimen.solid_fraction\" = 0.54, \"test[0].target_strain\" = 0.002, \"test[1].duration\" = 0.02 }";
    const double size_fraction = 0.54;   // the particle-count series
    const std::string mould_keys = "[\"specimen.diameter\", \"specimen.height\"]";
    // The base specimen: the scene's (quick: 30 mm, solid fraction 0.54, short tests).
    const double base_d = o.quick ? 0.03 : 0.05;
    const Specimen base = make_specimen(
        o, study_variants(o, o.quick ? "speed_accuracy_quick" : "speed_accuracy_base", mould_keys,
                          "[" + fmt("%.3f", base_d) + "]", "[1]", quick_set, o.quick)[0], base_d);

    std::vector<Row> rows;
    const double ref_fraction = o.quick ? 0.4 : 0.1;
    Tweak ref_tweak;
    ref_tweak.dt_safety = ref_fraction;
    rows.push_back(measure("reference", "dt fraction " + fmt("%.2g", ref_fraction), ref_fraction, base, ref_tweak));
    rows.back().is_reference = true;
    const Outcome reference = rows.back().out;
    Tweak def;   // the scene's dt fraction (the specimen follows the estimate with it)
    const Settings& made = base.world.settings;
    def.dt_safety = made.dt_follows_estimate && made.dt_safety > 0.0 ? made.dt_safety : 0.8;
    const Row def_row = measure("dt fraction", fmt("%.2g", def.dt_safety), def.dt_safety, base, def);

    const std::vector<double> fractions = o.quick ? std::vector<double>{} : std::vector<double>{0.2, 0.4, 0.95};
    const std::vector<double> factors = o.quick ? std::vector<double>{3.0} : std::vector<double>{3.0, 10.0, 30.0};
    const std::vector<double> densities = o.quick ? std::vector<double>{10.0} : std::vector<double>{10.0, 100.0, 1000.0};
    {
        std::vector<Row> dt_rows{def_row};
        for (double f : fractions) {
            Tweak t;
            t.dt_safety = f;
            dt_rows.push_back(measure("dt fraction", fmt("%.2g", f), f, base, t));
        }
        std::sort(dt_rows.begin(), dt_rows.end(), [](const Row& a, const Row& b) { return a.x < b.x; });
        rows.insert(rows.end(), dt_rows.begin(), dt_rows.end());
    }
    auto scaled = [&](const std::string& trick, const std::vector<double>& xs, auto set) {
        Row one = def_row;
        one.trick = trick;
        one.setting = "x 1";
        one.x = 1.0;
        rows.push_back(one);
        for (double x : xs) {
            Tweak t = def;
            set(t, x);
            rows.push_back(measure(trick, "x " + fmt("%g", x), x, base, t));
        }
    };
    scaled("density", densities, [](Tweak& t, double x) { t.density = x; });
    scaled("loading rate", factors, [](Tweak& t, double x) { t.rate = x; });
    scaled("Burger's time", factors, [](Tweak& t, double x) { t.burgers = x; });
    {   // [contacts] shear_carry = "project": the cheaper carry of the linear contacts
        Row one = def_row;
        one.trick = "shear carry";
        one.setting = "rotate (default)";
        rows.push_back(one);
        Tweak t = def;
        t.projected = true;
        rows.push_back(measure("shear carry", "project", 1.0, base, t));
    }
    for (Row& r : rows) r.ref = &reference;

    // Particle count: against the largest mould; seed scatter at 40 mm. The 30 and 40 mm
    // moulds jam below the scene's 0.58 (0.553 and 0.572 reached), so this series packs
    // every mould at 0.54.
    std::vector<Row> size_rows;
    std::vector<Outcome> seed_outcomes;
    const std::string size_set = "{ \"specimen.solid_fraction\" = " + fmt("%.2f", size_fraction) + " }";
    if (!o.quick) {
        for (double d : {0.03, 0.04, 0.05, 0.06}) {
            const Specimen sp = make_specimen(
                o, study_variants(o, "speed_accuracy_" + fmt("%.0fmm", d * 1e3), mould_keys, "[" + fmt("%.3f", d) + "]",
                                  "[1]", size_set, true)[0], d);
            const std::string setting = fmt("%.0f mm", d * 1e3) + " (" + std::to_string(sp.world.balls.size()) + " balls)";
            size_rows.push_back(measure("particles", setting, d, sp, def));
        }
        for (Row& r : size_rows) r.ref = &size_rows.back().out;
        size_rows.back().is_reference = true;
        const auto seed_variants = study_variants(o, "speed_accuracy_40mm", mould_keys, "[0.040]", "[1, 2, 3]", size_set, true);
        seed_outcomes.push_back(size_rows[1].out);   // 40 mm, seed 1
        for (const StudyVariant& v : seed_variants) {
            if (v.seed == 1) continue;
            try {
                const Specimen sp = make_specimen(o, v, 0.04);
                seed_outcomes.push_back(measure("particles seed", "40 mm seed " + std::to_string(v.seed), 0.04, sp, def).out);
            } catch (const std::runtime_error& e) {
                std::cout << "seed " << v.seed << " left out: " << e.what() << "\n";
            }
        }
    }
    const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    // Report.
    const fs::path report = o.report.empty() ? o.work / "speed_accuracy.md" : o.report;
    fs::create_directories(report.parent_path().empty() ? fs::path(".") : report.parent_path());
    const fs::path png = report.parent_path() / (report.stem().string() + ".png");
    std::vector<Row> plotted = rows;
    plotted.insert(plotted.end(), size_rows.begin(), size_rows.end());
    // (size rows against the largest mould, which is their reference and is not plotted)
    plot_pareto(png, plotted, base.scene.name + ": error against cost of each speed-up trick");

    std::ostringstream md;
    md << "| trick | setting | steps | wall s | CPU s | speed-up (steps) | speed-up (CPU) | peak-stress error | E error | "
          "creep-strain error | E_kin/W |\n| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
    auto line = [&](const Row& r) {
        md << "| " << r.trick << " | " << r.setting << " | " << r.out.steps << " | " << fmt("%.1f", r.out.seconds) << " | "
           << fmt("%.1f", r.out.cpu) << " | " << fmt("%.2f", static_cast<double>(r.ref->steps) / r.out.steps) << " | "
           << fmt("%.2f", r.ref->cpu / r.out.cpu)
           << " | " << (r.is_reference ? "ref" : pct(rel(r.out.peak, r.ref->peak))) << " | "
           << (r.is_reference ? "ref" : pct(rel(r.out.youngs, r.ref->youngs))) << " | "
           << (r.is_reference ? "ref" : pct(rel(r.out.creep, r.ref->creep))) << " | " << fmt("%.2e", r.out.kinetic_to_work)
           << " |\n";
    };
    for (const Row& r : rows) line(r);
    std::ostringstream ref_text;
    ref_text << "reference: " << reference.steps << " steps, dt " << fmt("%.3e", reference.dt) << " s, peak "
             << fmt("%.4e", reference.peak) << " Pa, E " << fmt("%.4e", reference.youngs) << " Pa, creep strain "
             << fmt("%.4e", reference.creep) << ", E_kin/W " << fmt("%.2e", reference.kinetic_to_work);
    md << "\n" << ref_text.str() << "\n";
    if (!size_rows.empty()) {
        md << "\nParticle count (error against the largest mould, same seed 1, every mould at solid fraction "
           << fmt("%.2f", size_fraction) << "; dt fraction " << fmt("%.2g", def.dt_safety) << "):\n\n| trick | setting | steps | wall s | CPU s | speed-up (steps) | speed-up (CPU) | peak-stress error | E error | "
              "creep-strain error | E_kin/W |\n| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
        for (const Row& r : size_rows) line(r);
        auto scatter = [&](auto get) {
            if (seed_outcomes.size() < 2) return 0.0;
            double m = 0.0, s2 = 0.0;
            for (const Outcome& x : seed_outcomes) m += get(x);
            m /= static_cast<double>(seed_outcomes.size());
            for (const Outcome& x : seed_outcomes) s2 += (get(x) - m) * (get(x) - m);
            return std::sqrt(s2 / static_cast<double>(seed_outcomes.size() - 1)) / m;
        };
        md << "\nSeed scatter at 40 mm (seeds 1, 2, 3; sample std / mean): peak " << pct(scatter([](const Outcome& x) { return x.peak; }))
           << ", E " << pct(scatter([](const Outcome& x) { return x.youngs; })) << ", creep strain "
           << pct(scatter([](const Outcome& x) { return x.creep; })) << ".\n";
        md << "Per seed (peak Pa, E Pa, creep):";
        for (const Outcome& x : seed_outcomes) md << " (" << fmt("%.4e", x.peak) << ", " << fmt("%.4e", x.youngs) << ", " << fmt("%.4e", x.creep) << ")";
        md << "\n";
    }
    md << "\nCheapest setting of each trick under 1 % and 5 % worst error (peak, E, creep), fewest steps:\n\n";
    for (const std::string t : {"dt fraction", "density", "loading rate", "Burger's time", "shear carry"})
        for (double bound : {0.01, 0.05}) {
            const Row* r = cheapest_within(rows, t, bound);
            md << "- " << t << " < " << fmt("%.0f", bound * 100) << " %: ";
            if (r) md << r->setting << " (" << fmt("%.2f", static_cast<double>(reference.steps) / r->out.steps)
                      << "x fewer steps than the reference, worst error " << pct(worst(*r)) << ")\n";
            else md << "none\n";
        }
    md << "\nTotal benchmark wall time " << fmt("%.0f", total) << " s, CPU time " << fmt("%.0f", cpu_seconds()) << " s (the process; packing included).\n";
    {
        std::ofstream out(report);
        out << "# Speed and accuracy of the speed-up tricks (generated by benchmarks/speed_accuracy"
            << (o.quick ? " --quick" : "") << ")\n\n"
            << "Scene " << o.scene.filename().string() << (o.quick ? " (quick: 30 mm, short tests)" : "")
            << "; figure " << png.filename().string() << ".\n\n"
            << "One packed and bonded specimen per mould size; every run starts from a copy of it. The reference is "
               "the scene's specimen tested at the smallest dt fraction, nothing scaled. The tricks run at the scene's dt "
               "fraction (" << fmt("%.2g", def.dt_safety) << "), so each trick's x 1 row is that dt error alone. "
               "Density scaling multiplies the masses after packing (the specimen is the same). Errors are signed, "
               "relative to the reference: peak axial stress and Young's modulus of the uniaxial test, axial strain at "
               "the end of the creep hold. Cost: steps and the process CPU time of both tests (one thread); wall "
               "seconds are shown but depend on what else runs (load average " << fmt("%.1f", load_at_start) << " at the "
               "start, " << fmt("%.1f", load_average()) << " at the end), so only steps and CPU time compare. "
               "E_kin/W: the largest kinetic energy over the platens' work during loading.\n\n"
            << md.str();
    }
    std::cout << "\n" << md.str() << "wrote " << report.string() << " and " << png.string() << "\n";

    if (!o.quick) return 0;
    // Checks of the quick run (a 30 mm specimen, 69 balls; measured values in the comments).
    int failed = 0;
    auto check = [&](const std::string& what, double value, double lo, double hi) {
        const bool ok = value >= lo && value <= hi;
        std::cout << (ok ? "ok   " : "FAIL ") << what << ": " << value << " (in [" << lo << ", " << hi << "])\n";
        failed += !ok;
    };
    auto find = [&](const std::string& trick, double x) -> const Row& {
        return *std::find_if(rows.begin(), rows.end(), [&](const Row& r) { return r.trick == trick && r.x == x; });
    };
    // Leapfrog is second order: halving dt from 0.8 to 0.4 of the limit leaves 3/4 of the
    // 0.8 error in the difference; 1 % is the tighter of the two accuracy tiers (measured 0.13 %).
    check("dt fraction 0.8 vs 0.4: worst error", worst(find("dt fraction", def.dt_safety)), 0.0, 0.01);
    // Dimensional analysis: Burger's time x 3 leaves the quasi-static response unchanged; what
    // differs is inertia, O(E_kin/W = 5e-3 at x 3), plus the 0.8 dt error (0.13 %): 1 % bound (measured 0.28 %).
    check("Burger's time x 3: worst error", worst(find("Burger's time", 3.0)), 0.0, 0.01);
    // The same speed-up by the loading rate alone changes the physics: less Maxwell relaxation
    // in the 3x shorter loading, E stiffer (t_load / tau_m = 0.5 -> 0.17); at least 5 % (measured 21 %).
    check("loading rate x 3: E / E_ref - 1", rel(find("loading rate", 3.0).out.youngs, reference.youngs), 0.05, 1.0);
    // E_kin of the same velocity field is proportional to the mass, W is not: x 10 at
    // density x 10 (dissipation of the start-up waves differs: +-30 %; measured 10.4).
    check("density x 10: (E_kin/W) / (E_kin/W at x 1)",
          find("density", 10.0).out.kinetic_to_work / find("density", 1.0).out.kinetic_to_work, 7.0, 13.0);
    return failed ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv)
{
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto next = [&]() -> std::string {
            if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
            return argv[++i];
        };
        if (a == "--quick") o.quick = true;
        else if (a == "--scene") o.scene = next();
        else if (a == "--work") o.work = next();
        else if (a == "--report") o.report = next();
        else {
            std::cerr << "usage: speed_accuracy [--quick] [--scene FILE] [--work DIR] [--report FILE.md]\n";
            return 2;
        }
    }
    try {
        return run(o);
    } catch (const std::exception& e) {
        std::cerr << "speed_accuracy: " << e.what() << "\n";
        return 2;
    }
}
