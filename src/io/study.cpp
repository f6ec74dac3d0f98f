// io/study.cpp -- see study.hpp.
#include "io/study.hpp"

#include "core/check.hpp"
#include "io/hdf5_file.hpp"
#include "io/lab_run.hpp"
#include "io/plots.hpp"

#include <toml++/toml.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

namespace adem {

namespace fs = std::filesystem;

namespace {

std::string value_text(const toml::node& n, bool quote_strings)
{
    std::ostringstream out;
    if (auto s = n.as_string()) out << (quote_strings ? "\"" + s->get() + "\"" : s->get());
    else if (auto d = n.as_floating_point()) out << format_number(d->get());
    else if (auto i = n.as_integer()) out << i->get();
    else if (auto b = n.as_boolean()) out << (b->get() ? "true" : "false");
    else if (auto a = n.as_array()) {
        out << "[";
        for (std::size_t k = 0; k < a->size(); ++k) out << (k ? ", " : "") << value_text(*a->get(k), true);
        out << "]";
    } else if (auto t = n.as_table()) {
        out << "{ ";
        bool first = true;
        for (auto&& [key, v] : *t) {
            out << (first ? "" : ", ") << key.str() << " = " << value_text(v, true);
            first = false;
        }
        out << " }";
    }
    return out.str();
}

// One step of a key path: a key, then an optional array index.
struct PathStep {
    std::string key;
    std::optional<std::size_t> index;
};

// "a.b[2].c" -> steps; empty on a malformed path.
std::vector<PathStep> split_path(const std::string& path)
{
    std::vector<PathStep> steps;
    std::stringstream in(path);
    std::string part;
    while (std::getline(in, part, '.')) {
        PathStep s;
        const auto open = part.find('[');
        s.key = part.substr(0, open);
        if (s.key.empty()) return {};
        if (open != std::string::npos) {
            if (part.back() != ']' || part.size() < open + 3) return {};
            const std::string digits = part.substr(open + 1, part.size() - open - 2);
            if (digits.find_first_not_of("0123456789") != std::string::npos) return {};
            s.index = std::stoul(digits);
        }
        steps.push_back(s);
    }
    if (path.empty() || path.back() == '.') return {};
    return steps;
}

// A copy of `value` fitted to the type of the node it replaces (an integer for a float
// key becomes a float; an integral float for an integer key becomes an integer).
template <class Put>
void put_fitted(const toml::node& old, const toml::node& value, Put&& put)
{
    if (old.is_floating_point() && value.is_integer()) put(toml::value<double>(static_cast<double>(value.as_integer()->get())));
    else if (old.is_integer() && value.is_floating_point() && std::floor(value.as_floating_point()->get()) == value.as_floating_point()->get())
        put(toml::value<std::int64_t>(static_cast<std::int64_t>(value.as_floating_point()->get())));
    else value.visit([&](auto&& v) { put(v); });
}

// Sets the node at `path` (which must exist) to `value`; returns "" or what is wrong.
std::string set_at(toml::table& root, const std::string& path, const toml::node& value)
{
    const std::vector<PathStep> steps = split_path(path);
    if (steps.empty()) return "is not a key path: keys joined by '.', an array element as key[i]";
    toml::table* table = &root;
    std::string where;
    for (std::size_t k = 0; k < steps.size(); ++k) {
        const PathStep& s = steps[k];
        const bool last = k + 1 == steps.size();
        toml::node* n = table->get(s.key);
        const std::string here = where.empty() ? s.key : where + "." + s.key;
        if (!n) return "the scene has no " + here + (where.empty() ? "" : " (no key " + s.key + " in [" + where + "])") +
                       ": a study sets only keys the scene has";
        if (s.index) {
            toml::array* a = n->as_array();
            if (!a) return here + " is not an array: drop [" + std::to_string(*s.index) + "]";
            if (*s.index >= a->size())
                return here + " has " + std::to_string(a->size()) + " element(s): index " + std::to_string(*s.index) +
                       " is out of range";
            toml::node* e = a->get(*s.index);
            if (last) {
                const auto pos = a->cbegin() + static_cast<std::ptrdiff_t>(*s.index);
                put_fitted(*e, value, [&](auto&& v) { a->replace(pos, v); });
                return "";
            }
            table = e->as_table();
            if (!table) return here + "[" + std::to_string(*s.index) + "] is not a table";
            where = here + "[" + std::to_string(*s.index) + "]";
            continue;
        }
        if (last) {
            put_fitted(*n, value, [&](auto&& v) { table->insert_or_assign(s.key, v); });
            return "";
        }
        table = n->as_table();
        if (!table) return here + " is not a table";
        where = here;
    }
    return "";
}

std::string read_text(const fs::path& p, bool& ok)
{
    std::ifstream in(p, std::ios::binary);
    ok = static_cast<bool>(in);
    std::ostringstream s;
    if (ok) s << in.rdbuf();
    return s.str();
}

std::string dquote(const std::string& s) { return "\"" + s + "\""; }

// The seeds of `node` (an array of distinct integers >= 0), problems into `problems`.
std::vector<std::uint64_t> read_seeds(const toml::node& node, const std::string& field, std::vector<Problem>& problems)
{
    std::vector<std::uint64_t> seeds;
    const toml::array* a = node.as_array();
    if (!a || a->empty()) {
        problems.push_back({field, value_text(node, true), "must be a non-empty array of distinct integers >= 0"});
        return seeds;
    }
    std::set<std::int64_t> seen;
    for (const toml::node& e : *a) {
        const auto i = e.value_exact<std::int64_t>();
        if (!i || *i < 0 || !seen.insert(*i).second) {
            problems.push_back({field, value_text(node, true), "must be a non-empty array of distinct integers >= 0"});
            return {};
        }
        seeds.push_back(static_cast<std::uint64_t>(*i));
    }
    return seeds;
}

std::vector<std::string> read_parameter(const toml::node* node, std::vector<Problem>& problems)
{
    std::vector<std::string> keys;
    const std::string allowed = "must be a key path of the scene (\"bonds.radius_multiplier\", \"test[0].strain_rate\") "
                                "or a non-empty array of them";
    if (!node) {
        problems.push_back({"study.parameter", "", "is required: " + allowed});
    } else if (auto s = node->value_exact<std::string>()) {
        keys.push_back(*s);
    } else if (const toml::array* a = node->as_array(); a && !a->empty()) {
        for (const toml::node& e : *a) {
            if (auto k = e.value_exact<std::string>()) keys.push_back(*k);
            else {
                problems.push_back({"study.parameter", value_text(*node, true), allowed});
                return {};
            }
        }
    } else {
        problems.push_back({"study.parameter", value_text(*node, true), allowed});
    }
    return keys;
}

std::string join(const std::vector<std::string>& keys, const char* sep)
{
    std::string out;
    for (std::size_t k = 0; k < keys.size(); ++k) out += (k ? sep : "") + keys[k];
    return out;
}

std::string csv_field(const std::string& s)
{
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string out = "\"";
    for (char c : s) out += (c == '"' ? std::string("\"\"") : std::string(1, c));
    return out + "\"";
}

std::string number_text(const std::optional<double>& x) { return x ? format_number(*x) : ""; }

std::uint64_t fnv1a(const std::string& s)
{
    std::uint64_t h = 14695981039346656037ull;
    for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
    return h;
}

bool wall_clock(const std::string& quantity)
{
    return quantity == "seconds" || quantity == "packing_seconds" || quantity == "prepare_seconds";
}

void write_rows_csv(const fs::path& path, const std::string& header, const std::vector<std::string>& lines)
{
    const fs::path partial = path.string() + ".partial";
    {
        std::ofstream out(partial);
        if (!out) throw std::runtime_error("cannot write " + partial.string());
        out << header << '\n';
        for (const std::string& l : lines) out << l << '\n';
        if (!out) throw std::runtime_error("cannot write " + partial.string());
    }
    fs::rename(partial, path);
}

// The specimen's rows (packing, bonds) beside a shared specimen file, replayed on reuse.
void save_specimen_rows(const fs::path& path, const std::vector<LabSummaryRow>& rows)
{
    std::vector<std::string> lines;
    for (const LabSummaryRow& r : rows)
        if (r.test == "specimen") lines.push_back(r.quantity + "," + format_number(r.value) + "," + r.unit);
    write_rows_csv(path, "quantity,value,unit", lines);
}

std::vector<LabSummaryRow> load_specimen_rows(const fs::path& path)
{
    std::vector<LabSummaryRow> rows;
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);   // header
    while (std::getline(in, line)) {
        std::stringstream s(line);
        LabSummaryRow r{"specimen", "", 0.0, ""};
        std::string v;
        std::getline(s, r.quantity, ',');
        std::getline(s, v, ',');
        std::getline(s, r.unit, ',');
        r.value = std::stod(v);
        rows.push_back(r);
    }
    return rows;
}

void write_table_h5(const fs::path& path, const Study& study, const std::vector<StudyRow>& rows)
{
    const fs::path partial = path.string() + ".partial";
    std::vector<std::string> col_study, col_parameter, col_text, col_test, col_quantity, col_unit;
    std::vector<double> col_number, col_value;
    std::vector<std::int64_t> col_seed;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (const StudyRow& r : rows) {
        col_study.push_back(study.name);
        col_parameter.push_back(study.parameter);
        col_text.push_back(r.parameter_value);
        col_number.push_back(r.parameter_number.value_or(nan));
        col_seed.push_back(static_cast<std::int64_t>(r.seed));
        col_test.push_back(r.test);
        col_quantity.push_back(r.quantity);
        col_value.push_back(r.value);
        col_unit.push_back(r.unit);
    }
    const std::vector<hsize_t> dims{rows.size()};
    h5::Id file = h5::create_file(partial);
    h5::write_attribute(file.get(), "program", std::string("asphalt-dem"));
    h5::write_attribute(file.get(), "version", std::string(ADEM_VERSION));
    h5::write_attribute(file.get(), "study_path", study.path);
    h5::write_attribute(file.get(), "study_text", study.text);
    {
        h5::Id g = h5::create_group(file.get(), "table", true);
        h5::write_strings(g.get(), "study", col_study);
        h5::write_strings(g.get(), "parameter", col_parameter);
        h5::write_strings(g.get(), "parameter_value", col_text);
        h5::write_dataset<double>(g.get(), "parameter_number", col_number, dims);
        h5::write_dataset<std::int64_t>(g.get(), "seed", col_seed, dims);
        h5::write_strings(g.get(), "test", col_test);
        h5::write_strings(g.get(), "quantity", col_quantity);
        h5::write_dataset<double>(g.get(), "value", col_value, dims);
        h5::write_strings(g.get(), "unit", col_unit);
        g.close("H5Gclose", "/table");
    }
    h5::close_file(file, partial);
    fs::rename(partial, path);
}

// One figure per quantity of interest present in the table.
std::vector<fs::path> plot_study(const fs::path& dir, const std::string& stem, const Study& study,
                                 const std::vector<StudyRow>& rows)
{
    std::vector<fs::path> out;
    const bool numeric = std::all_of(study.variants.begin(), study.variants.end(),
                                     [](const StudyVariant& v) { return v.value_number.has_value(); });
    std::string x_label;   // the keys set to each value: "specimen.diameter = specimen.height"
    for (char c : study.parameter) x_label += c == '+' ? std::string(" = ") : std::string(1, c);
    double x_scale = 1.0;
    bool log_x = false;
    if (numeric && !study.variants.empty()) {   // the unit the scene reader read the key in
        std::set<std::string> units;
        std::stringstream keys(study.parameter);
        for (std::string key; std::getline(keys, key, '+');) {
            const auto& known = study.variants.front().scene.key_units;
            const auto u = known.find(key);
            units.insert(u == known.end() ? "-" : u->second);
        }
        std::string unit = units.size() == 1 ? *units.begin() : "-";
        if (unit == "Pa") { unit = "MPa"; x_scale = 1e-6; }
        else if (unit == "m") { unit = "mm"; x_scale = 1e3; }
        x_label += " [" + unit + "]";
        // Values spanning a decade or more (a geometric series of moduli, viscosities) on a log axis.
        double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
        for (const StudyVariant& v : study.variants) lo = std::min(lo, *v.value_number), hi = std::max(hi, *v.value_number);
        log_x = lo > 0.0 && hi >= 10.0 * lo;
    }
    if (!numeric) {
        x_label += " (";
        std::set<std::size_t> done;
        for (const StudyVariant& v : study.variants)
            if (done.insert(v.value_index).second)
                x_label += (done.size() > 1 ? ", " : "") + std::to_string(v.value_index) + " = " + v.value_label;
        x_label += ")";
    }
    std::vector<std::pair<std::string, std::string>> keys;   // (test, quantity), in table order
    for (const StudyRow& r : rows)
        if ((r.quantity == "youngs_modulus" || r.quantity == "poisson_ratio" || r.quantity == "peak_stress" ||
             r.quantity == "strain_at_end" || r.quantity == "broken_tension") &&
            std::find(keys.begin(), keys.end(), std::pair{r.test, r.quantity}) == keys.end())
            keys.emplace_back(r.test, r.quantity);
    for (const auto& [test, quantity] : keys) {
        std::map<std::uint64_t, PlotSeries> per_seed;
        std::map<double, std::pair<double, int>> sum;   // x -> (sum, count)
        std::string unit;
        for (const StudyRow& r : rows) {
            if (r.test != test || r.quantity != quantity) continue;
            unit = r.unit;
            std::size_t index = 0;
            for (const StudyVariant& v : study.variants)
                if (v.value_text == r.parameter_value) index = v.value_index;
            const double x = numeric ? *r.parameter_number : static_cast<double>(index);
            PlotSeries& s = per_seed[r.seed];
            s.title = "seed " + std::to_string(r.seed);
            s.style = "points pointsize 1.5";
            s.points.emplace_back(x, r.value);
            sum[x].first += r.value;
            sum[x].second += 1;
        }
        PlotSpec p;
        p.title = study.name + ": " + test + " " + quantity;
        p.x_label = x_label;
        p.x_scale = x_scale;
        p.log_x = log_x;
        p.y_scale = unit == "Pa" ? 1e-6 : 1.0;
        p.y_label = quantity + " [" + (unit == "Pa" ? std::string("MPa") : unit) + "]";
        PlotSeries mean{"mean over seeds", {}, "linespoints pointtype 7"};
        for (const auto& [x, sc] : sum) mean.points.emplace_back(x, sc.first / sc.second);
        p.series.push_back(mean);
        for (auto& [seed, s] : per_seed) p.series.push_back(s);
        const fs::path png = dir / (stem + "_" + test + "_" + quantity + ".png");
        plot_lines(png, p);
        out.push_back(png);
    }
    return out;
}

}  // namespace

Study read_study(const std::string& path, bool quick)
{
    Study st;
    st.path = path;
    st.quick = quick;
    bool readable = false;
    st.text = read_text(path, readable);
    if (!readable) throw InputError(path, {{"(file)", "", "cannot be read"}});
    toml::table root;
    try {
        root = toml::parse(st.text, path);
    } catch (const toml::parse_error& e) {
        std::ostringstream where;
        where << "line " << e.source().begin.line << ", column " << e.source().begin.column;
        throw InputError(path, {{"(syntax)", where.str(), std::string(e.description())}});
    }
    std::vector<Problem> problems;
    auto known = [&](const toml::table& t, const std::string& table, std::set<std::string> keys) {
        for (auto&& [k, v] : t)
            if (!keys.count(std::string(k.str())))
                problems.push_back({table.empty() ? std::string(k.str()) : table + "." + std::string(k.str()),
                                    value_text(v, true), "unknown key"});
    };
    known(root, "", {"study", "output"});
    const toml::table* t = root["study"].as_table();
    if (!t) throw InputError(path, {{"study", "", "is required: a [study] table"}});
    known(*t, "study", {"name", "description", "scene", "parameter", "values", "seeds", "set", "quick"});
    st.name = fs::path(path).stem().string();
    if (const toml::node* n = t->get("name")) {
        if (auto s = n->value_exact<std::string>(); s && !s->empty() && s->find('/') == std::string::npos) st.name = *s;
        else problems.push_back({"study.name", value_text(*n, true), "must be a non-empty string without '/'"});
    }
    if (const toml::node* n = t->get("description")) st.description = n->value_or(std::string());
    st.output_directory = "results/studies";
    if (const toml::table* o = root["output"].as_table()) {
        known(*o, "output", {"directory"});
        if (const toml::node* n = o->get("directory")) {
            if (auto s = n->value_exact<std::string>(); s && !s->empty()) st.output_directory = *s;
            else problems.push_back({"output.directory", value_text(*n, true), "must be a non-empty string (a path)"});
        }
    }
    const std::vector<std::string> keys = read_parameter(t->get("parameter"), problems);
    st.parameter = join(keys, "+");

    // The full study's values and seeds, then --quick's replacements.
    const toml::array* values = nullptr;
    if (const toml::node* n = t->get("values")) {
        values = n->as_array();
        if (!values || values->empty()) {
            problems.push_back({"study.values", value_text(*n, true), "must be a non-empty array of values for the parameter"});
            values = nullptr;
        }
    } else {
        problems.push_back({"study.values", "", "is required: a non-empty array of values for the parameter"});
    }
    std::vector<std::uint64_t> seeds;
    if (const toml::node* n = t->get("seeds")) seeds = read_seeds(*n, "study.seeds", problems);
    struct Override {
        std::string field, key;   // "study.set" or "study.quick.set"; the scene's key path
        const toml::node* value;
    };
    std::vector<Override> overrides;   // study.set, then quick's set
    auto read_set = [&](const toml::node& n, const std::string& field) {
        if (const toml::table* set = n.as_table())
            for (auto&& [k, v] : *set) overrides.push_back({field, std::string(k.str()), &v});
        else problems.push_back({field, value_text(n, true), "must be a table { \"key.path\" = value, ... }"});
    };
    if (const toml::node* n = t->get("set")) read_set(*n, "study.set");
    if (const toml::node* q = t->get("quick")) {
        const toml::table* qt = q->as_table();
        if (!qt) problems.push_back({"study.quick", value_text(*q, true), "must be a table { values, seeds, set }"});
        else {
            known(*qt, "study.quick", {"values", "seeds", "set"});
            if (quick) {
                if (const toml::node* n = qt->get("values")) {
                    values = n->as_array();
                    if (!values || values->empty()) {
                        problems.push_back({"study.quick.values", value_text(*n, true), "must be a non-empty array"});
                        values = nullptr;
                    }
                }
                if (const toml::node* n = qt->get("seeds")) seeds = read_seeds(*n, "study.quick.seeds", problems);
                if (const toml::node* n = qt->get("set")) read_set(*n, "study.quick.set");
            }
        }
    }
    // The scene, relative to the study file.
    fs::path scene_path;
    std::string scene_text;
    if (const toml::node* n = t->get("scene")) {
        if (auto s = n->value_exact<std::string>(); s && !s->empty()) {
            scene_path = fs::path(path).parent_path() / *s;
            bool ok = false;
            scene_text = read_text(scene_path, ok);
            if (!ok) problems.push_back({"study.scene", dquote(*s), "cannot be read (" + scene_path.string() +
                                                                        "; the path is relative to the study file)"});
        } else {
            problems.push_back({"study.scene", value_text(*n, true), "must be a path to a [specimen] scene file"});
        }
    } else {
        problems.push_back({"study.scene", "", "is required: the base [specimen] scene, relative to the study file"});
    }
    if (!problems.empty()) throw InputError(path, problems);

    const Scene base = parse_scene(scene_text, scene_path.string());   // the scene's own errors, house style
    if (!base.specimen)
        throw InputError(path, {{"study.scene", dquote(scene_path.string()), "must be a [specimen] scene (a study runs lab tests)"}});
    if (seeds.empty()) seeds.push_back(base.seed);
    const toml::table base_root = toml::parse(scene_text, scene_path.string());
    const bool seed_only = keys.size() == 1 && keys[0] == "run.seed";
    if (seed_only) seeds = {0};   // the values are the seeds

    for (std::size_t i = 0; i < values->size(); ++i) {
        const toml::node& value = *values->get(i);
        for (std::uint64_t seed : seeds) {
            toml::table root_v = base_root;
            for (const auto& o : overrides)
                if (std::string why = set_at(root_v, o.key, *o.value); !why.empty())
                    problems.push_back({o.field + "." + o.key, value_text(*o.value, true), why});
            if (!seed_only) {
                const toml::value<std::int64_t> s(static_cast<std::int64_t>(seed));
                if (!root_v.get("run")) root_v.insert("run", toml::table{});
                root_v["run"].as_table()->insert_or_assign("seed", s);
                // specimen.seed always: parse_scene does not read run.seed of a [specimen] scene (yet)
                if (toml::table* sp = root_v["specimen"].as_table()) sp->insert_or_assign("seed", s);
            }
            for (const std::string& key : keys)
                if (std::string why = set_at(root_v, key, value); !why.empty())
                    problems.push_back({"study.parameter", dquote(key), why});
            if (!problems.empty()) throw InputError(path, problems);
            if (seed_only) {
                const auto s = value.value_exact<std::int64_t>();
                if (!s || *s < 0) throw InputError(path, {{"study.values", value_text(*values, true),
                                                           "must be integers >= 0 for parameter run.seed"}});
                if (toml::table* sp = root_v["specimen"].as_table()) sp->insert_or_assign("seed", *s);
            }
            std::ostringstream text;
            text << root_v << '\n';
            StudyVariant v;
            v.value_index = i;
            v.value_text = value_text(value, false);
            if (auto x = value.value<double>(); x && (value.is_integer() || value.is_floating_point())) v.value_number = *x;
            v.value_label = v.value_text;
            if (const toml::table* vt = value.as_table())
                if (auto d = (*vt)["distribution"].value<std::string>()) v.value_label = *d;
            v.scene = parse_scene(text.str(), scene_path.string() + " (study " + st.name + ": " + st.parameter + " = " +
                                                  v.value_text + ", seed " + std::to_string(seed_only ? 0 : seed) + ")");
            v.seed = seed_only ? static_cast<std::uint64_t>(*value.value_exact<std::int64_t>()) : seed;
            st.variants.push_back(std::move(v));
        }
    }
    return st;
}

StudyResult run_study(const Study& study, const RunOptions& options)
{
    const auto start = std::chrono::steady_clock::now();
    const fs::path dir = options.output_directory.empty() ? study.output_directory : options.output_directory;
    const std::string stem = study.name + (study.quick ? "_quick" : "");
    const fs::path root = dir / stem;
    fs::create_directories(root / "specimens");
    StudyResult result;
    for (std::size_t k = 0; k < study.variants.size(); ++k) {
        const StudyVariant& v = study.variants[k];
        Scene scene = v.scene;
        char hash[17];
        std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(fnv1a(scene.specimen_fingerprint)));
        const fs::path specimen = root / "specimens" / ("specimen_" + std::string(hash) + ".h5");
        const fs::path specimen_rows = root / "specimens" / ("specimen_" + std::string(hash) + ".csv");
        scene.specimen_file = specimen.string();
        RunOptions o = options;
        o.output_directory = root / ("value_" + std::to_string(v.value_index) + "_seed_" + std::to_string(v.seed));
        o.verbose = false;
        if (options.verbose)
            std::cout << "variant " << k + 1 << "/" << study.variants.size() << ": " << study.parameter << " = "
                      << v.value_text << ", seed " << v.seed << std::flush;
        const LabRunSummary r = run_lab_scene(scene, o);
        std::vector<LabSummaryRow> rows;   // the specimen's rows, made now or saved when it was made
        if (r.specimen_reused) {
            if (fs::exists(specimen_rows)) rows = load_specimen_rows(specimen_rows);
        } else {
            save_specimen_rows(specimen_rows, r.rows);
        }
        for (const LabSummaryRow& x : r.rows)
            if (!r.specimen_reused || x.test != "specimen") rows.push_back(x);
        for (const LabSummaryRow& x : rows)
            if (!wall_clock(x.quantity))
                result.rows.push_back({v.value_text, v.value_number, v.seed, x.test, x.quantity, x.value, x.unit});
        if (options.verbose)
            std::cout << ": " << (r.specimen_reused ? "specimen reused, " : "specimen made, ") << r.wall_seconds
                      << " s\n";
    }
    std::vector<std::string> lines;
    for (const StudyRow& r : result.rows)
        lines.push_back(csv_field(study.name) + "," + csv_field(study.parameter) + "," + csv_field(r.parameter_value) +
                        "," + number_text(r.parameter_number) + "," + std::to_string(r.seed) + "," + csv_field(r.test) +
                        "," + csv_field(r.quantity) + "," + format_number(r.value) + "," + csv_field(r.unit));
    result.csv = dir / (stem + ".csv");
    result.h5 = dir / (stem + ".h5");
    write_rows_csv(result.csv, "study,parameter,parameter_value,parameter_number,seed,test,quantity,value,unit", lines);
    write_table_h5(result.h5, study, result.rows);
    result.figures = plot_study(dir, stem, study, result.rows);
    result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
}

}  // namespace adem
