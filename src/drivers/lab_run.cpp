// drivers/lab_run.cpp -- see lab_run.hpp.
#include "drivers/lab_run.hpp"

#include "drivers/lab_figures.hpp"
#include "engine/step.hpp"
#include "io/checkpoint.hpp"
#include "io/csv.hpp"
#include "io/output_files.hpp"

#include <charconv>
#include <chrono>
#include <iostream>
#include <map>

namespace adem {

namespace fs = std::filesystem;

History lab_history(const std::vector<LabRecord>& records)
{
    History h;
    h.columns = {
        {"time", "s", "time; creep: from the end of the stress ramp (negative during it)"},
        {"axial_strain", "-", "(H0 - H) / H0 from the platen gap, compression positive (theory.md §11.1)"},
        {"radial_strain", "-", "lateral gauge over the shell balls, expansion positive (theory.md §11.2)"},
        {"axial_stress", "Pa", "mean of the two platens' forces over the initial area, compression positive"},
        {"stress_top", "Pa", "top platen's force over the initial area, compression positive"},
        {"stress_bottom", "Pa", "bottom platen's force over the initial area, compression positive"},
        {"target_stress", "Pa", "creep: the servo's target stress; uniaxial: 0"},
        {"kinetic_energy", "J", "kinetic energy of the specimen"},
        {"work_in", "J", "net work done on the specimen by the platens and loads since the start"},
        {"bonds_intact", "-", "bonds still intact"},
        {"bonds_broken", "-", "bonds broken so far"},
        {"phase", "-", "uniaxial: 0 loading, 1 unloading; creep: 0 stress ramp, 1 hold"}};
    for (const LabRecord& r : records)
        h.rows.push_back({r.time, r.axial_strain, r.radial_strain, r.stress, r.stress_top, r.stress_bottom,
                          r.target_stress, r.kinetic, r.work, r.bonds_intact, r.bonds_broken,
                          static_cast<double>(r.phase)});
    return h;
}

namespace {

void write_summary(const fs::path& path, const std::vector<LabSummaryRow>& rows)
{
    std::vector<std::vector<std::string>> cells;
    for (const LabSummaryRow& r : rows) {
        char value[32];   // %.10g, independent of the locale
        const auto end = std::to_chars(value, value + sizeof value, r.value, std::chars_format::general, 10).ptr;
        cells.push_back({r.test, r.quantity, std::string(value, end), r.unit});
    }
    write_csv(path, {"test", "quantity", "value", "unit"}, cells);
}

// A test's length in steps is known only once the specimen's time step is. Each [[test]]
// that would take more than its max_steps (lab/lab_tests.hpp) is refused here, naming its
// key, before any test runs: not run for hours until max_steps stops it. Upper bounds: a
// uniaxial test loads over target_strain / (strain_rate dt) steps and unloads over at
// most as many; a creep test takes (ramp_time + duration) / dt.
void check_test_lengths(const Scene& s, double dt)
{
    std::vector<Problem> problems;
    const auto refuse = [&](const std::string& key, double value, const std::string& how, double steps,
                            std::int64_t max_steps) {
        if (steps <= static_cast<double>(max_steps)) return;   // NaN and inf are refused too
        problems.push_back({key, format_number(value),
                            how + " at the specimen's dt = " + format_number(dt) + " s takes about " +
                                format_number(steps) + " steps; a test may take at most " +
                                format_number(static_cast<double>(max_steps))});
    };
    for (std::size_t i = 0; i < s.tests.size(); ++i) {
        const LabTest& t = s.tests[i];
        const std::string path = "test[" + std::to_string(i) + "]";
        if (t.kind == LabTest::Kind::uniaxial) {
            const UniaxialSpec& u = t.uniaxial;
            const double steps = (u.unload ? 2.0 : 1.0) * u.target_strain / (u.strain_rate * dt);
            refuse(path + ".strain_rate", u.strain_rate, "with target_strain = " + format_number(u.target_strain),
                   steps, u.max_steps);
        } else if (t.kind == LabTest::Kind::creep) {
            const CreepSpec& c = t.creep;
            refuse(path + ".duration", c.duration, "with ramp_time = " + format_number(c.ramp_time) + " s",
                   (c.ramp_time + c.duration) / dt, c.max_steps);
        }
    }
    if (!problems.empty()) throw InputError(s.path, std::move(problems));
}

World make_or_load_specimen(const Scene& s, const fs::path& file, LabRunSummary& summary, std::vector<LabSummaryRow>& rows,
                            bool verbose, bool progress, const SpecimenHooks& hooks)
{
    if (fs::exists(file)) {
        CheckpointInfo info;
        World w;
        try {
            w = load_checkpoint(file, &info);
        } catch (const CheckpointError& e) {   // damaged, or of another checkpoint format: never reused
            throw InputError(s.path, {{"specimen.file", file.string(),
                                       std::string(e.what()) + ": delete it to make a new specimen"}});
        }
        if (info.note != s.specimen_fingerprint)
            throw InputError(s.path, {{"specimen.file", file.string(),
                                       "was prepared from other [specimen], [materials], [contacts] or [bonds] "
                                       "tables (or run.seed/dt_safety): delete it, or point specimen.file elsewhere"}});
        summary.specimen_reused = true;
        if (verbose) std::cout << "specimen: reused " << file.string() << " (" << w.balls.size() << " balls, "
                               << w.bond_count() << " bonds)\n";
        return w;
    }
    SpecimenReport rep;
    const auto start = std::chrono::steady_clock::now();
    SpecimenSpec spec = *s.specimen;
    if (progress) spec.packing.progress = &std::cerr;
    World w = prepare_specimen(spec, rep, verbose ? &std::cout : nullptr);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::string t = "specimen";
    rows.push_back({t, "particles", static_cast<double>(rep.packing.particles), "-"});
    rows.push_back({t, "solid_fraction", rep.packing.solid_fraction, "-"});
    rows.push_back({t, "packing_unbalanced_ratio", rep.packing.unbalanced_ratio, "-"});
    rows.push_back({t, "packing_steps", static_cast<double>(rep.packing.steps), "-"});
    rows.push_back({t, "packing_seconds", rep.packing.seconds, "s"});
    rows.push_back({t, "mean_overlap_over_radius", rep.packing.mean_overlap_over_radius, "-"});
    rows.push_back({t, "largest_diameter", rep.packing.largest_d, "m"});
    rows.push_back({t, "smallest_diameter", rep.packing.smallest_d, "m"});
    rows.push_back({t, "packing_stress", rep.packing_stress, "Pa"});
    rows.push_back({t, "seated_stress", rep.seated_stress, "Pa"});
    rows.push_back({t, "seating_steps", static_cast<double>(rep.seating_steps), "-"});
    rows.push_back({t, "bonds", static_cast<double>(rep.bonds), "-"});
    rows.push_back({t, "bond_coordination", rep.coordination, "-"});
    rows.push_back({t, "settle_unbalanced_ratio", rep.settle_ratio, "-"});
    rows.push_back({t, "settle_steps", static_cast<double>(rep.settle_steps), "-"});
    rows.push_back({t, "prepare_seconds", seconds, "s"});
    rows.push_back({t, "dt", w.settings.dt, "s"});
    if (hooks.made) hooks.made(rows);
    fs::create_directories(file.parent_path().empty() ? fs::path(".") : file.parent_path());
    save_checkpoint(w, file, {s.text, s.specimen->packing.seed, s.specimen_fingerprint, {}});
    return w;
}

// The test's figure (drivers/lab_figures.hpp); a test with no record draws none and says so.
void plot_test(const fs::path& png, const Scene& s, const LabTest& test, const std::vector<LabRecord>& records,
               std::vector<fs::path>& files)
{
    if (plot_lines(png, lab_test_figure(s, test, records))) files.push_back(png);
    else std::cerr << "no figure " << png.filename().string() << ": test " << test.name << " recorded no row\n";
}

}  // namespace

LabRunSummary run_lab_scene(Scene& s, const RunOptions& options, const SpecimenHooks& hooks)
{
    const auto start = std::chrono::steady_clock::now();
    const fs::path dir = options.output_directory.empty() ? s.output.directory : options.output_directory;
    const bool verbose = options.verbose;
    LabRunSummary summary;
    std::vector<LabSummaryRow> rows;
    const OutputLock lock(dir, s.output.stem);
    summary.specimen = s.specimen_file.empty() ? output_file(dir, s.output.stem + "_specimen.h5", "output.stem")
                                               : fs::path(s.specimen_file);
    const World specimen = make_or_load_specimen(s, summary.specimen, summary, rows, verbose, options.progress, hooks);
    if (hooks.ready) hooks.ready();
    if (!summary.specimen_reused) summary.files.push_back(summary.specimen);
    check_test_lengths(s, specimen.settings.dt);

    std::map<std::string, std::string> provenance = {
        {"scene_path", s.path}, {"scene_name", s.name}, {"seed", std::to_string(s.seed)},
        {"specimen", summary.specimen.string()}};
    if (!s.overrides.empty()) provenance["overrides"] = join_overrides(s.overrides);
    for (const LabTest& test : s.tests) {
        if (test.kind == LabTest::Kind::none) continue;
        World w = specimen;
        w.settings.local_damping = s.world.settings.local_damping;
        w.settings.threads = s.world.settings.threads;
        w.settings.energy_check_every = s.world.settings.energy_check_every;
        w.settings.shear_projected = s.world.settings.shear_projected;   // the tests' carry; the specimen was made exact
        ResultWriter writer(dir, s.output.stem + "_" + test.name, s.text, provenance);
        // Snapshots at the start, every output.snapshot_every steps, at the turn (uniaxial) and
        // at the end; a step already taken is not taken twice.
        std::int64_t last_snapshot = -1;
        const auto snapshot = [&](const World& x) {
            if (x.step == last_snapshot) return;
            writer.add_snapshot(snapshot_of(x));
            last_snapshot = x.step;
        };
        const auto every = [&](const World& x) {
            if (s.output.snapshot_every > 0 && x.step % s.output.snapshot_every == 0) snapshot(x);
        };
        snapshot(w);
        std::ostream* progress = options.progress ? &std::cerr : nullptr;
        std::vector<LabRecord> records;
        const std::string& t = test.name;
        if (test.kind == LabTest::Kind::uniaxial) {
            const UniaxialResult r =
                run_uniaxial(w, test.uniaxial, progress, snapshot, every);
            records = r.records;
            rows.push_back({t, "youngs_modulus", r.youngs_modulus, "Pa"});
            rows.push_back({t, "poisson_ratio", r.poisson_ratio, "-"});
            rows.push_back({t, "poisson_ratio_initial", r.poisson_ratio_initial, "-"});
            rows.push_back({t, "poisson_ratio_secant", r.poisson_ratio_secant, "-"});
            rows.push_back({t, "fit_points", r.fit_points, "-"});
            rows.push_back({t, "peak_stress", r.peak_stress, "Pa"});
            rows.push_back({t, "strain_at_peak", r.strain_at_peak, "-"});
            rows.push_back({t, "max_kinetic_to_work", r.max_kinetic_to_work, "-"});
            rows.push_back({t, "platen_imbalance", r.platen_imbalance, "-"});
            rows.push_back({t, "broken_tension", static_cast<double>(r.broken_tension), "-"});
            rows.push_back({t, "broken_shear", static_cast<double>(r.broken_shear), "-"});
            rows.push_back({t, "steps", static_cast<double>(r.steps), "-"});
            rows.push_back({t, "seconds", r.seconds, "s"});
        } else {
            const CreepResult r = run_creep(w, test.creep, progress, every);
            records = r.records;
            rows.push_back({t, "max_stress_error", r.max_stress_error, "-"});
            rows.push_back({t, "rms_stress_error", r.rms_stress_error, "-"});
            rows.push_back({t, "strain_at_hold_start", r.strain_at_hold_start, "-"});
            rows.push_back({t, "strain_at_end", r.strain_at_end, "-"});
            rows.push_back({t, "broken_tension", static_cast<double>(r.broken_tension), "-"});
            rows.push_back({t, "broken_shear", static_cast<double>(r.broken_shear), "-"});
            rows.push_back({t, "steps", static_cast<double>(r.steps), "-"});
            rows.push_back({t, "seconds", r.seconds, "s"});
        }
        snapshot(w);
        writer.finish(lab_history(records), w.breakages);
        summary.files.insert(summary.files.end(), {writer.h5_path(), writer.csv_path(), writer.xdmf_path()});
        plot_test(output_file(dir, s.output.stem + "_" + test.name + ".png", "test.name"), s, test, records,
                  summary.files);
        if (verbose) {
            std::cout << "test " << t << ":";
            for (const LabSummaryRow& r : rows)
                if (r.test == t) std::cout << ' ' << r.quantity << " = " << r.value << (r.unit == "-" ? "" : " " + r.unit) << ';';
            std::cout << '\n';
        }
    }
    const fs::path table = output_file(dir, s.output.stem + "_summary.csv", "output.stem");
    write_summary(table, rows);
    summary.files.push_back(table);
    summary.rows = rows;
    summary.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return summary;
}

}  // namespace adem
