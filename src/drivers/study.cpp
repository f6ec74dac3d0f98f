// drivers/study.cpp -- see study.hpp.
#include "drivers/study.hpp"

#include "drivers/lab_figures.hpp"
#include "drivers/lab_run.hpp"
#include "io/csv.hpp"
#include "io/output_files.hpp"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>
#include <tuple>

namespace adem {

namespace fs = std::filesystem;

namespace {

bool wall_clock(const std::string& quantity)
{
    return quantity == "seconds" || quantity == "packing_seconds" || quantity == "prepare_seconds";
}

// The specimen's rows (packing, bonds) beside a shared specimen file, replayed on reuse.
void save_specimen_rows(const fs::path& path, const std::vector<LabSummaryRow>& rows)
{
    std::vector<std::vector<std::string>> cells;
    for (const LabSummaryRow& r : rows)
        if (r.test == "specimen") cells.push_back({r.quantity, format_number(r.value), r.unit});
    write_csv(path, {"quantity", "value", "unit"}, cells);
}

std::vector<LabSummaryRow> load_specimen_rows(const fs::path& path)
{
    const CsvTable t = read_csv(path);
    std::vector<LabSummaryRow> rows;
    for (std::size_t k = 0; k < t.rows.size(); ++k) {
        const auto& c = t.rows[k];
        double v = 0.0;
        if (c.size() != 3 || !parse_csv_number(c[1], t.decimal_comma, v))
            throw InputError(path.string(), {{"line " + std::to_string(t.lines[k]), "",
                                              "a row quantity,value,unit (the file is written by asphalt-dem study)"}});
        rows.push_back({"specimen", c[0], v, c[2]});
    }
    return rows;
}

// One figure per quantity of interest present in the table (drivers/lab_figures.hpp).
std::vector<fs::path> plot_study(const fs::path& dir, const std::string& stem, const Study& study,
                                 const std::vector<StudyRow>& rows)
{
    std::vector<fs::path> out;
    for (const StudyFigure& f : study_figures(study, rows)) {
        const fs::path png = dir / (stem + "_" + f.test + "_" + f.quantity + ".png");
        if (plot_lines(png, f.spec)) out.push_back(png);
        else std::cerr << "no figure " << png.filename().string() << ": no finite " << f.quantity << " in the table\n";
    }
    return out;
}

// "variant K/N: KEY = VALUE, seed S", K counted from 1 in table order (a shard's too).
std::string variant_name(const Study& study, std::size_t k)
{
    const StudyVariant& v = study.variants[k];
    return "variant " + std::to_string(k + 1) + "/" + std::to_string(study.variants.size()) + ": " + study.parameter +
           " = " + v.value_text + ", seed " + std::to_string(v.seed);
}

// DIR/STEM/specimens/specimen_<hash>, the shared specimen of a variant (+ .h5, .csv).
std::string specimen_base(const fs::path& root, const Scene& scene)
{
    Fnv1a64 h;
    h.add(scene.specimen_fingerprint.data(), scene.specimen_fingerprint.size());
    return (root / "specimens" / ("specimen_" + h.hex())).string();
}

// What one variant gave.
struct VariantOutcome {
    std::vector<StudyRow> rows;      // its rows (failed and keep_going: the one "failed" row)
    std::exception_ptr error;        // set when it failed
    std::string message;             // the error's what()
    bool specimen_reused = false;
    double seconds = 0.0;
};

// Runs variant k into root/value_<i>_seed_<s>/; never throws: a failure is in the outcome.
// Touches nothing shared but the specimen files, which run_study orders.
// `specimen_ready` is called once its specimen file is in place.
VariantOutcome run_variant(const Study& study, std::size_t k, const fs::path& root, const RunOptions& options,
                           const std::function<void()>& specimen_ready)
{
    const StudyVariant& v = study.variants[k];
    Scene scene = v.scene;
    const std::string specimen = specimen_base(root, scene);
    const fs::path specimen_rows = specimen + ".csv";
    scene.specimen_file = specimen + ".h5";
    RunOptions o = options;
    o.output_directory = root / ("value_" + std::to_string(v.value_index) + "_seed_" + std::to_string(v.seed));
    o.verbose = false;
    VariantOutcome out;
    try {
        // The rows are saved beside the specimen before it is: whoever finds it finds them.
        SpecimenHooks hooks;
        hooks.made = [&](const std::vector<LabSummaryRow>& rows) { save_specimen_rows(specimen_rows, rows); };
        hooks.ready = specimen_ready;
        const LabRunSummary r = run_lab_scene(scene, o, hooks);
        std::vector<LabSummaryRow> rows;   // the specimen's rows, made now or saved when it was made
        if (r.specimen_reused && fs::exists(specimen_rows)) rows = load_specimen_rows(specimen_rows);
        for (const LabSummaryRow& x : r.rows)
            if (!r.specimen_reused || x.test != "specimen") rows.push_back(x);
        for (const LabSummaryRow& x : rows)
            if (!wall_clock(x.quantity))
                out.rows.push_back({v.value_text, v.value_number, v.seed, x.test, x.quantity, x.value, x.unit, "ok", "", k});
        out.specimen_reused = r.specimen_reused;
        out.seconds = r.wall_seconds;
    } catch (const std::exception& e) {
        out.error = std::current_exception();
        out.message = e.what();
    } catch (...) {
        out.error = std::current_exception();
        out.message = "an exception that is not a std::exception";
    }
    if (out.error) {
        out.rows.clear();
        out.rows.push_back({v.value_text, v.value_number, v.seed, "", "", std::numeric_limits<double>::quiet_NaN(), "",
                            "failed", out.message, k});
    }
    return out;
}

// The rows of every variant run, in table order.
struct VariantsRun {
    std::vector<StudyRow> rows;
    std::size_t failed = 0;
};

// Runs the variants `todo` (indices, in table order) on up to `jobs` threads. One job runs
// them in order on this thread, naming each before it starts (its progress line follows);
// more print one line per finished variant. A variant starts once an earlier variant of
// `todo` with the same specimen has it in place, or when every such variant has ended (none
// made it: a failure): the first makes the specimen, as in the serial order, and the others
// reuse it, so two threads never write one specimen file and none packs one twice.
VariantsRun run_variants(const Study& study, const std::vector<std::size_t>& todo, const fs::path& root,
                         const RunOptions& options, const StudyOptions& so)
{
    const bool serial = so.jobs <= 1 || todo.size() <= 1;
    RunOptions o = options;
    if (!serial) o.progress = false;   // one rewritten progress line per terminal, not per thread
    std::vector<std::size_t> group(todo.size());   // position in todo of the first variant with its specimen
    std::map<std::string, std::size_t> first;
    for (std::size_t p = 0; p < todo.size(); ++p)
        group[p] = first.emplace(study.variants[todo[p]].scene.specimen_fingerprint, p).first->second;

    enum class State { waiting, running, done };
    std::vector<State> state(todo.size(), State::waiting);
    std::vector<bool> specimen_ready(todo.size(), false);
    std::vector<VariantOutcome> outcomes(todo.size());
    std::mutex m;                      // guards state, specimen_ready, outcomes, stop, the output streams
    std::condition_variable changed;
    bool stop = false;                 // a variant failed without keep_going: start no other
    const auto may_start = [&](std::size_t p) {
        bool all_done = true;
        for (std::size_t q = group[p]; q < p; ++q) {
            if (group[q] != group[p]) continue;
            if (specimen_ready[q]) return true;
            all_done = all_done && state[q] == State::done;
        }
        return all_done;
    };
    const auto worker = [&] {
        std::unique_lock lock(m);
        for (;;) {
            std::size_t next = todo.size();
            bool waiting = false;
            for (std::size_t p = 0; p < todo.size() && next == todo.size(); ++p) {
                if (state[p] != State::waiting) continue;
                waiting = true;
                if (may_start(p)) next = p;
            }
            if (stop || !waiting) return;
            if (next == todo.size()) {
                changed.wait(lock);
                continue;
            }
            state[next] = State::running;
            const std::size_t k = todo[next];
            // The variant's own line, ended before its runs show their progress line (stderr, rewritten in place).
            if (serial && options.verbose) std::cout << variant_name(study, k) << std::endl;
            lock.unlock();
            VariantOutcome out = run_variant(study, k, root, o, [&, next] {
                const std::lock_guard<std::mutex> ready(m);
                specimen_ready[next] = true;
                changed.notify_all();
            });
            lock.lock();
            std::ostringstream how;
            how << (out.specimen_reused ? "specimen reused, " : "specimen made, ") << out.seconds << " s";
            if (out.error) std::cerr << variant_name(study, k) << ": failed: " << out.message << '\n';
            else if (options.verbose && serial) std::cout << "  " << how.str() << '\n';
            else if (options.verbose) std::cout << variant_name(study, k) << ": " << how.str() << std::endl;
            if (out.error && !so.keep_going) stop = true;
            outcomes[next] = std::move(out);
            state[next] = State::done;
            changed.notify_all();
        }
    };
    if (serial) {
        worker();
    } else {
        std::vector<std::thread> threads;
        for (std::size_t t = 0; t < std::min<std::size_t>(so.jobs, todo.size()); ++t) threads.emplace_back(worker);
        for (std::thread& t : threads) t.join();
    }
    VariantsRun run;
    for (const VariantOutcome& out : outcomes) {
        if (out.error && !so.keep_going) std::rethrow_exception(out.error);   // the first in table order
        if (out.error) ++run.failed;
        run.rows.insert(run.rows.end(), out.rows.begin(), out.rows.end());
    }
    return run;
}

// The study's table (STEM.csv, STEM.h5) and figures from result.rows, as a serial run writes them.
void write_table_and_figures(StudyResult& result, const fs::path& dir, const std::string& stem, const Study& study)
{
    result.csv = dir / (stem + ".csv");
    result.h5 = dir / (stem + ".h5");
    write_study_csv(result.csv, study, result.rows);
    write_study_h5(result.h5, study, result.rows);
    result.figures = plot_study(dir, stem, study, result.rows);
}

}  // namespace

StudyResult run_study(const Study& study, const RunOptions& options, const StudyOptions& study_options)
{
    const auto start = std::chrono::steady_clock::now();
    const fs::path dir = options.output_directory.empty() ? study.output_directory : options.output_directory;
    const std::string stem = study.name + (study.quick ? "_quick" : "");
    const fs::path root = dir / stem;
    fs::create_directories(root / "specimens");
    std::vector<std::size_t> todo;
    for (std::size_t k = 0; k < study.variants.size(); ++k)
        if (!study_options.shard || study_options.shard->holds(k)) todo.push_back(k);
    VariantsRun run = run_variants(study, todo, root, options, study_options);
    StudyResult result;
    result.rows = std::move(run.rows);
    result.failed = run.failed;
    result.variants_run = todo.size();
    if (study_options.shard) {
        result.shard_file = output_file(dir, shard_file_name(stem, *study_options.shard), "study.name");
        write_study_shard(result.shard_file, study, *study_options.shard, result.rows);
    } else {
        write_table_and_figures(result, dir, stem, study);
    }
    result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
}

StudyResult merge_study(const Study& study, const RunOptions& options)
{
    const auto start = std::chrono::steady_clock::now();
    const fs::path dir = options.output_directory.empty() ? study.output_directory : options.output_directory;
    const std::string stem = study.name + (study.quick ? "_quick" : "");

    // Every DIR/STEM.shard-K-of-N.csv, by N, then K.
    struct Found {
        fs::path path;
        StudyShardFile file;
    };
    std::vector<Found> shards;
    const std::string prefix = stem + ".shard-";
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
        const std::string name = e.path().filename().string();
        if (!name.starts_with(prefix) || !name.ends_with(".csv")) continue;
        std::string k_of_n = name.substr(prefix.size(), name.size() - prefix.size() - 4);
        const std::size_t of = k_of_n.find("-of-");
        if (of == std::string::npos || !parse_shard(k_of_n.replace(of, 4, "/"))) continue;
        shards.push_back({e.path(), read_study_shard(e.path())});
    }
    if (shards.empty())
        throw InputError((dir / (prefix + "K-of-N.csv")).string(),
                         {{"(files)", "", "none found: run `asphalt-dem study " + study.path +
                                              " --shard K/N` for K = 1..N first, into this directory (or copy the "
                                              "shard files here)"}});
    std::sort(shards.begin(), shards.end(), [](const Found& a, const Found& b) {
        return std::tie(a.file.shard.n, a.file.shard.k, a.path) < std::tie(b.file.shard.n, b.file.shard.k, b.path);
    });

    // One study, one set of variants, one build, one split, each shard once.
    const ShardStamp mine = shard_stamp(study);
    const auto build_of = [](const ShardStamp& s) {
        return "asphalt-dem " + s.version + " (commit " + s.commit + "; " + s.build + ")";
    };
    const auto shard_text = [](StudyShard s) { return std::to_string(s.k) + " of " + std::to_string(s.n); };
    const std::size_t n = shards.front().file.shard.n;
    std::map<std::size_t, fs::path> seen;
    for (const Found& f : shards) {
        const std::string file = f.path.string();
        const ShardStamp& st = f.file.stamp;
        if (st.study_checksum != mine.study_checksum)
            throw InputError(file, {{"study_fnv1a64", st.study_checksum,
                                     "is not that of the study file " + study.path + " (" + mine.study_checksum +
                                         "): a shard of another study file (or of an earlier version of it)"}});
        if (st.variants_checksum != mine.variants_checksum || st.variants != mine.variants)
            throw InputError(file, {{"variants_fnv1a64", st.variants_checksum,
                                     "is not that of this study's variants (" + mine.variants_checksum +
                                         "): the base scene, --quick or --set differ; merge with those the shards ran with"}});
        if (build_of(st) != build_of(mine))
            throw InputError(file, {{"build", build_of(st),
                                     "is not this program's, " + build_of(mine) + ": merge shards of one build, with it"}});
        if (f.file.shard.n != n)
            throw InputError(file, {{"shard", shard_text(f.file.shard),
                                     "is of another split than " + shards.front().path.string() + " (" +
                                         shard_text(shards.front().file.shard) +
                                         "): merge the shards of one --shard K/N split; move the others away"}});
        if (const auto [at, fresh] = seen.emplace(f.file.shard.k, f.path); !fresh)
            throw InputError(file, {{"shard", shard_text(f.file.shard),
                                     "is a duplicate: " + at->second.string() + " holds that shard too"}});
        if (f.path.filename() != shard_file_name(stem, f.file.shard))
            throw InputError(file, {{"shard", shard_text(f.file.shard),
                                     "differs from the file's name: a renamed shard file (its name must be " +
                                         shard_file_name(stem, f.file.shard) + ")"}});
    }
    for (std::size_t k = 1; k <= n; ++k)
        if (!seen.count(k))
            throw InputError((dir / shard_file_name(stem, {k, n})).string(),
                             {{"(file)", "", "is missing: shard " + shard_text({k, n}) + " has not run or not finished "
                                             "(asphalt-dem study " + study.path + " --shard " + std::to_string(k) + "/" +
                                             std::to_string(n) + ")"}});

    // The rows in table order; every variant in its shard, and there.
    StudyResult result;
    std::vector<bool> present(study.variants.size(), false);
    for (const Found& f : shards)
        for (const StudyRow& r : f.file.rows) {
            if (!f.file.shard.holds(r.variant))
                throw InputError(f.path.string(), {{"variant", std::to_string(r.variant),
                                                    "is not of shard " + shard_text(f.file.shard) +
                                                        " (variant mod N = K - 1): the file is damaged"}});
            present[r.variant] = true;
            result.rows.push_back(r);
        }
    for (std::size_t k = 0; k < present.size(); ++k)
        if (!present[k])
            throw InputError((dir / shard_file_name(stem, {k % n + 1, n})).string(),
                             {{"variant", std::to_string(k), "has no row: the shard file is damaged (" +
                                                                 variant_name(study, k) + ")"}});
    std::stable_sort(result.rows.begin(), result.rows.end(),
                     [](const StudyRow& a, const StudyRow& b) { return a.variant < b.variant; });
    for (const StudyRow& r : result.rows)
        if (r.status == "failed") ++result.failed;
    result.variants_run = 0;
    write_table_and_figures(result, dir, stem, study);
    result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
}

}  // namespace adem
