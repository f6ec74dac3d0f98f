// app/main.cpp -- the command line: asphalt-dem run | check | study | paper | verify | scene-help.
// Library code throws; this is the one place that reports and chooses the exit code.
#include "engine/step.hpp"
#include "core/provenance.hpp"
#include "drivers/lab_run.hpp"
#include "drivers/paper.hpp"
#include "drivers/run.hpp"
#include "io/output_files.hpp"
#include "io/scene.hpp"
#include "drivers/study.hpp"
#include "suite/suite.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <thread>
#include <unistd.h>

namespace {

// Progress only on a terminal, never in CI.
bool interactive() { return isatty(fileno(stderr)) && std::getenv("CI") == nullptr; }

// Where the scenes, studies and pages are: beside an installed program (PREFIX/bin/asphalt-dem
// reads PREFIX/share/asphalt-dem, `cmake --install`), else the source tree it was built from.
std::filesystem::path data_root()
{
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        const std::filesystem::path share = exe.parent_path().parent_path() / "share" / "asphalt-dem";
        if (std::filesystem::is_directory(share / "verification" / "scenes", ec)) return share;
    }
    return adem::verify::default_source_dir();
}

int run_command(const std::string& path, const std::vector<std::string>& sets, const std::string& output_dir, bool quiet,
                std::int64_t checkpoint_every, const std::string& restart)
{
    adem::Scene scene = adem::read_scene(path, sets);
    adem::RunOptions options;
    options.output_directory = output_dir;
    options.checkpoint_every = checkpoint_every;
    options.restart = restart;
    if (scene.specimen && (checkpoint_every > 0 || !restart.empty()))
        throw adem::InputError(path, {{"--checkpoint-every / --restart", "given for a [specimen] scene",
                                       "scene runs only: a [specimen] scene's tests start from its saved specimen "
                                       "(STEM_specimen.h5), which is their checkpoint"}});
    options.progress = !quiet && interactive();
    options.verbose = !quiet;
    if (scene.specimen) {   // a graded specimen made at run time, then its [[test]]s
        if (!quiet) std::cout << "scene " << scene.name << ": specimen " << scene.specimen->packing.mould_diameter_m
                              << " m x " << scene.specimen->packing.mould_height_m << " m, " << scene.tests.size()
                              << " test(s)\n";
        const adem::LabRunSummary r = adem::run_lab_scene(scene, options);
        if (!quiet) {
            std::cout << "done in " << r.wall_seconds << " s; results:\n";
            for (const auto& f : r.files) std::cout << "  " << f.string() << "\n";
            std::cout << "  (NAME.h5: history, snapshots, breakages; NAME.csv: history; NAME.xdmf: ParaView;\n"
                         "   *_summary.csv: one row per measured quantity)\n";
        }
        return 0;
    }
    const adem::RunSummary r = adem::run_scene(scene, options);
    if (!quiet)
        std::cout << "done: " << r.steps << " steps, simulated " << r.simulated_time << " s in " << r.wall_seconds
                  << " s (dt = " << r.dt << " s, estimated limit " << r.dt_estimate << " s)\n"
                  << "  history and snapshots: " << r.h5.string() << "\n"
                  << "  history as CSV:        " << r.csv.string() << "\n"
                  << "  ParaView:              " << r.xdmf.string() << "\n";
    if (!quiet && checkpoint_every > 0)
        std::cout << "  checkpoint:            " << adem::checkpoint_path(scene, options).string()
                  << " (the last one saved; continue with --restart)\n";
    return 0;
}

int check_command(const std::string& path, const std::vector<std::string>& sets)
{
    adem::Scene scene = adem::read_scene(path, sets);
    if (scene.specimen) {
        const auto& p = scene.specimen->packing;
        std::cout << "scene " << scene.name << " is valid: specimen " << p.mould_diameter_m << " m x "
                  << p.mould_height_m << " m at solid fraction " << p.solid_fraction << ", seed " << p.seed << ", "
                  << (scene.specimen->bonds ? "bonded" : "unbonded") << ", " << scene.tests.size()
                  << " test(s); the specimen is made at run time\n  " << adem::preparation_notes(*scene.specimen)
                  << '\n';
        return 0;
    }
    adem::prepare_scene(scene);
    const adem::TimeStepEstimate est = adem::estimate_critical_time_step(scene.world);
    std::cout << "scene " << scene.name << " is valid: " << scene.world.balls.size() << " balls, "
              << scene.world.bond_count() << " bonds, " << scene.world.walls.size() << " walls, "
              << scene.world.contact_candidates() << " candidate contacts\n"
              << "  dt = " << scene.world.settings.dt << " s, estimated stable limit " << est.dt << " s ("
              << est.describe() << "), " << scene.steps << " steps\n";
    return 0;
}

int study_command(const std::string& path, const std::vector<std::string>& sets, const std::string& output_dir, bool quick,
                  bool quiet, const adem::StudyOptions& study_options, bool merge)
{
    const adem::Study study = adem::read_study(path, quick, sets);   // every variant validated before any run
    adem::RunOptions options;
    options.output_directory = output_dir;
    options.progress = !quiet && interactive();
    options.verbose = !quiet;
    const auto& shard = study_options.shard;
    if (!quiet) {
        std::cout << "study " << study.name << (quick ? " (quick)" : "") << ": " << study.parameter << ", "
                  << study.variants.size() << " variant(s)";
        if (merge) std::cout << ", merged from its shard files";
        if (shard) {
            std::size_t mine = 0;
            for (std::size_t k = 0; k < study.variants.size(); ++k) mine += shard->holds(k) ? 1 : 0;
            std::cout << "; shard " << shard->k << "/" << shard->n << " runs " << mine
                      << " of them (variant index mod " << shard->n << " = " << shard->k - 1 << ")";
        }
        if (!merge && study_options.jobs > 1) std::cout << ", " << study_options.jobs << " at once";
        std::cout << "\n";
    }
    const adem::StudyResult r = merge ? adem::merge_study(study, options) : adem::run_study(study, options, study_options);
    if (!quiet) {
        std::cout << "done in " << r.wall_seconds << " s; " << r.rows.size() << " rows";
        if (r.failed > 0) std::cout << " (" << r.failed << " variant(s) failed: status = failed, with the error, in the table)";
        if (shard) {
            std::cout << ":\n  " << r.shard_file.string() << "\n  (when every shard 1.." << shard->n
                      << " is done: asphalt-dem study " << path << (quick ? " --quick" : "") << " --merge)\n";
            return 0;
        }
        std::cout << ":\n  " << r.csv.string() << "\n  " << r.h5.string() << "\n";
        for (const auto& f : r.figures) std::cout << "  " << f.string() << "\n";
    }
    return 0;
}

int paper_command(adem::PaperOptions options, const std::string& studies, const std::string& output_dir)
{
    if (!studies.empty()) options.studies_dir = studies;
    options.output_dir = output_dir;
    const adem::PaperResult r = adem::run_paper(options);
    std::cout << "paper" << (options.quick ? " (quick)" : "") << ": " << r.figures.size() << " figure(s) in "
              << r.wall_seconds << " s:\n";
    for (const adem::PaperFigure& f : r.figures) std::cout << "  " << (options.output_dir / f.file).string() << "\n";
    std::cout << "  " << r.figures_md.string() << "\n";
    return 0;
}

// Exit 0 when every selected case passed (skipped ones do not fail), 4 when one failed.
int verify_command(bool full, const std::string& only, const std::string& output_dir, bool quiet,
                   const std::string& data_dir, const std::string& source_dir, bool update_pages)
{
    namespace verify = adem::verify;
    verify::SuiteOptions options;
    if (!output_dir.empty()) options.output_dir = output_dir;
    options.source_dir = source_dir.empty() ? data_root() : std::filesystem::path(source_dir);
    options.data_dir = data_dir.empty() ? verify::default_data_dir(options.source_dir) : std::filesystem::path(data_dir);
    options.full = full;
    options.only = only;
    options.progress = !quiet;
    options.update_pages = update_pages;
    const verify::SuiteResult r = verify::run_suite(verify::all_cases(), options);
    std::cout << (r.failed == 0 ? "PASSED" : "FAILED") << ": " << r.cases.size() << " case(s), " << r.passed
              << " passed, " << r.failed << " failed, " << r.skipped << " skipped in " << r.seconds << " s\n"
              << "  report: " << r.report.string() << "\n  data:   " << r.json.string() << "\n";
    return r.failed == 0 ? 0 : 4;
}

// A whole number of steps >= 1, for CLI11 (its own range check prints the range of a double).
std::string positive_steps(std::string& text)
{
    std::int64_t n = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), n);
    if (ec != std::errc() || end != text.data() + text.size() || n < 1)
        return "must be a whole number of steps >= 1, not \"" + text + "\"";
    return "";
}

// A number of jobs >= 1 (at most 4096, far above any machine's cores).
std::string positive_jobs(std::string& text)
{
    unsigned n = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), n);
    if (ec != std::errc() || end != text.data() + text.size() || n < 1 || n > 4096)
        return "must be a whole number of jobs from 1 to 4096, not \"" + text + "\"";
    return "";
}

// K/N with whole numbers 1 <= K <= N.
std::string shard_of(std::string& text)
{
    if (!adem::parse_shard(text))
        return "must be K/N, whole numbers with 1 <= K <= N (shard K of N, e.g. 2/4), not \"" + text + "\"";
    return "";
}

unsigned jobs_of(const std::string& text) { return static_cast<unsigned>(std::stoul(text)); }

// The default of paper --jobs: every hardware thread (1 when the number is not known).
unsigned hardware_threads() { return std::max(1u, std::thread::hardware_concurrency()); }

// The first line of a command-line error, for the one line `main` prints.
std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

}  // namespace

int main(int argc, char** argv)
{
    CLI::App app{"asphalt-dem: discrete element model of visco-elastic asphalt mixtures\n"
                 "(after Cai, McDowell & Airey 2014). Every law is checked against an exact solution;\n"
                 "see README.md and paper/theory.md."};
    app.set_version_flag("--version", adem::version_line(), "print the version, the commit it was built from and the build");
    app.require_subcommand(1);

    std::string scene_path, output_dir;
    bool quiet = false;
    CLI::App* run = app.add_subcommand("run", "Run one scene file (TOML) and write NAME.h5 (history, snapshots, "
                                              "breakages), NAME.csv (history) and NAME.xdmf (open in ParaView).");
    run->add_option("scene", scene_path, "scene file, e.g. verification/scenes/two_ball_stretch.toml")->required();
    run->add_option("-o,--output-dir", output_dir, "directory for the results (default: the scene's output.directory)");
    run->add_flag("-q,--quiet", quiet, "print nothing but errors");
    std::vector<std::string> sets;
    const std::string set_help = "change one scene key, KEY=VALUE: KEY a key path as in error messages "
                                 "(bonds.kelvin_modulus, test[0].strain_rate), VALUE a TOML value (5e7, true, "
                                 "'\"burgers\"'); repeatable; recorded in the output's /provenance and scene text";
    run->add_option("--set", sets, set_help)->expected(1)->take_all();
    std::int64_t checkpoint_every = 0;
    std::string restart;
    run->add_option("--checkpoint-every", checkpoint_every,
                    "save DIR/NAME_checkpoint.h5 every N steps (the World, the schedule and the history so far)")
        ->check(CLI::Validator(positive_steps, "N >= 1"));
    run->add_option("--restart", restart,
                    "continue the run saved in this checkpoint (made from this scene file, or one changed only after "
                    "the checkpoint: run.steps, run.duration, output cadence, later [[schedule]] entries): the same "
                    "numbers as the run that was never stopped")
        ->check(CLI::ExistingFile);

    std::string check_path;
    CLI::App* check = app.add_subcommand("check", "Validate a scene file and print what it builds and its time step "
                                                  "against the estimated stable limit; writes nothing.");
    check->add_option("scene", check_path, "scene file")->required();
    check->add_option("--set", sets, set_help)->expected(1)->take_all();

    std::string study_path, study_dir;
    bool quick = false;
    CLI::App* study = app.add_subcommand("study", "Run a parametric study (TOML: a [specimen] scene, a parameter, its "
                                                  "values and seeds) and write one tidy table STUDY.csv/.h5 and figures.");
    study->add_option("study", study_path, "study file, e.g. paper/studies/radius_multiplier.toml")->required();
    study->add_option("-o,--output-dir", study_dir, "directory for the results (default: the study's output.directory)");
    study->add_option("--set", sets, set_help + " (of the study's base scene)")->expected(1)->take_all();
    study->add_flag("--quick", quick, "run the study's quick version (fewer values and seeds, smaller specimen)");
    study->add_flag("-q,--quiet", quiet, "print nothing but errors");
    adem::StudyOptions study_options;
    CLI::Option* keep_going = study->add_flag("--keep-going", study_options.keep_going,
                    "record a variant that fails (status = failed and its error in the table) and go on; without it "
                    "the study stops at the first failure, naming the variant");
    std::string study_jobs = "1", study_shard;
    CLI::Option* jobs = study->add_option("--jobs", study_jobs,
                    "run N variants at once, each on its own thread with its own World (default 1); the table is "
                    "the same, byte for byte, for any N")
        ->check(CLI::Validator(positive_jobs, "N"));
    CLI::Option* shard = study->add_option("--shard", study_shard,
                    "run only shard K of N: the variants whose index i (0-based, in table order: values outer, seeds "
                    "inner) has i mod N = K - 1; write DIR/STEM.shard-K-of-N.csv (its rows, the study file's "
                    "checksum, the build) instead of the table; then --merge")
        ->check(CLI::Validator(shard_of, "K/N"));
    bool study_merge = false;
    study->add_flag("--merge", study_merge,
                    "write the table and figures from the shard files DIR/STEM.shard-K-of-N.csv, K = 1..N, as the "
                    "serial run writes them; refused (exit 2) for a missing or duplicate shard, or one of another "
                    "study file, variants (--quick, --set, base scene), build or N")
        ->excludes(shard)
        ->excludes(jobs)
        ->excludes(keep_going);

    std::string verify_only, verify_dir, verify_data, verify_source;
    bool verify_full = false;
    CLI::App* verify = app.add_subcommand(
        "verify", "Run the verification cases (each compares the engine with a closed form, a reference solution, "
                  "a conservation law or a convergence order) and write DIR/report.md, DIR/verification.json and "
                  "DIR/NAME/ figures. Exit code: 0 every case passed (skipped ones do not fail), 4 some case "
                  "failed, 2 no case selected or bad input.");
    verify->add_flag("--full", verify_full, "run every case, the wider sweeps too (default: the quick set)");
    verify->add_option("--only", verify_only, "run only the cases whose name contains TEXT");
    verify->add_option("-o,--output-dir", verify_dir, "directory for the report (default: results/verification)");
    verify->add_option("--data", verify_data, "laboratory data folder (default: SOURCE/../shared/data if present; "
                                              "cases needing it are skipped without it)");
    verify->add_option("--source", verify_source, "the tree whose scenes and pages the cases use (default: "
                                                  "PREFIX/share/asphalt-dem of an installed program, else the "
                                                  "source tree this program was built from)");
    verify->add_flag("-q,--quiet", quiet, "no line per case, only the totals and the file paths");
    bool verify_pages = false;
    verify->add_flag("--update-pages", verify_pages, "rewrite the results region of each run case's teaching page "
                                                     "(SOURCE/verification/pages/NAME.md) from this run");

    adem::PaperOptions paper_options;
    paper_options.studies_dir = data_root() / "paper" / "studies";
    std::string paper_studies, paper_dir = "results/paper";
    CLI::App* paper = app.add_subcommand("paper", "Run every study of paper/studies (sorted by name) and collect the "
                                                  "paper-comparison figures and DIR/figures.md into one folder.");
    paper->add_flag("--quick", paper_options.quick, "run each study's quick version (about 2 min in all)");
    paper->add_option("-o,--output-dir", paper_dir, "directory for the figures (default: results/paper); the study "
                                                    "runs go to DIR/studies");
    paper->add_option("--studies", paper_studies, "folder of study files (default: paper/studies of the installed "
                                                          "share/asphalt-dem, else of the source tree)");
    paper->add_flag("-q,--quiet", paper_options.quiet, "print only the figure list");
    std::string paper_jobs = std::to_string(hardware_threads());
    paper->add_option("--jobs", paper_jobs,
                      "run N variants of each study at once (threads; default: the hardware threads, here " + paper_jobs +
                          ", in CI too); the figures and tables are the same for any N")
        ->check(CLI::Validator(positive_jobs, "N"));

    CLI::App* scene_help = app.add_subcommand("scene-help", "Print every table and key a scene file accepts, with units.");
    bool keys_only = false;
    scene_help->add_flag("--keys", keys_only, "print the keys only, one table per line (TABLE: KEY KEY ...): "
                                              "the list the reader checks scene files against");

    // Command-line misuse: one line, exit 2 (as bad input); --help and --version exit 0.
    try {
        app.parse(argc, argv);
    } catch (const CLI::Success& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::cerr << "usage error: " << first_line(e.what()) << " (asphalt-dem --help lists the commands)\n";
        return 2;
    }
    adem::run_files::handle_interrupts();   // SIGINT, SIGTERM: remove partial files, say what is left
    try {
        if (*run) return run_command(scene_path, sets, output_dir, quiet, checkpoint_every, restart);
        if (*check) return check_command(check_path, sets);
        if (*study) {
            study_options.jobs = jobs_of(study_jobs);
            if (!study_shard.empty()) study_options.shard = adem::parse_shard(study_shard);
            return study_command(study_path, sets, study_dir, quick, quiet, study_options, study_merge);
        }
        if (*verify) return verify_command(verify_full, verify_only, verify_dir, quiet, verify_data, verify_source, verify_pages);
        if (*paper) {
            paper_options.jobs = jobs_of(paper_jobs);
            return paper_command(paper_options, paper_studies, paper_dir);
        }
        if (*scene_help) {
            if (!keys_only) {
                std::cout << adem::scene_reference();
                return 0;
            }
            for (const adem::SceneTable& t : adem::scene_schema()) {
                std::cout << (t.table.empty() ? "(top level)" : t.table) << ":";
                for (const std::string& k : t.keys) std::cout << ' ' << k;
                std::cout << '\n';
            }
            return 0;
        }
    } catch (const adem::InputError& e) {
        std::cerr << e.what() << "\n";
        return 2;
    } catch (const adem::InstabilityError& e) {
        std::cerr << "instability: " << e.what() << "\nno result file was written\n";
        return 3;
    } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
