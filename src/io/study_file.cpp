// io/study_file.cpp -- see study_file.hpp.
#include "io/study_file.hpp"

#include "io/toml_reader.hpp"

#include <cmath>
#include <set>
#include <sstream>

namespace adem {

namespace fs = std::filesystem;

namespace {

// set_at() on an existing key only: a typo in a study is an error, not a new key.
std::string set_existing(toml::table& root, const std::string& path, const toml::node& value)
{
    std::string why = set_at(root, path, value, false);
    if (why.starts_with("the scene has no")) why += ": a study sets only keys the scene has";
    return why;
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

}  // namespace

Study read_study(const std::string& path, bool quick, const std::vector<std::string>& command_line)
{
    Study st;
    st.path = path;
    st.quick = quick;
    if (!read_file_text(path, st.text)) throw InputError(path, {{"(file)", "", "cannot be read"}});
    const toml::table root = parse_toml(st.text, path);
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
        const auto s = n->value_exact<std::string>();
        const std::string why = s ? file_name_rule(*s) : "must be a string (it names the study's files)";
        if (why.empty()) st.name = *s;
        else problems.push_back({"study.name", value_text(*n, true), why});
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
            if (!read_file_text(scene_path, scene_text)) problems.push_back({"study.scene", dquote(*s), "cannot be read (" + scene_path.string() +
                                                                        "; the path is relative to the study file)"});
        } else {
            problems.push_back({"study.scene", value_text(*n, true), "must be a path to a [specimen] scene file"});
        }
    } else {
        problems.push_back({"study.scene", "", "is required: the base [specimen] scene, relative to the study file"});
    }
    if (!problems.empty()) throw InputError(path, problems);

    const Scene base = parse_scene(scene_text, scene_path.string(), command_line);   // the scene's own errors, house style
    if (!base.specimen)
        throw InputError(path, {{"study.scene", dquote(scene_path.string()), "must be a [specimen] scene (a study runs lab tests)"}});
    if (seeds.empty()) seeds.push_back(base.seed);
    const toml::table base_root = parse_toml(base.text, scene_path.string());   // with the overrides
    const bool seed_only = keys.size() == 1 && keys[0] == "run.seed";
    if (seed_only) seeds = {0};   // the values are the seeds

    for (std::size_t i = 0; i < values->size(); ++i) {
        const toml::node& value = *values->get(i);
        for (std::uint64_t seed : seeds) {
            toml::table root_v = base_root;
            for (const auto& o : overrides)
                if (std::string why = set_existing(root_v, o.key, *o.value); !why.empty())
                    problems.push_back({o.field + "." + o.key, value_text(*o.value, true), why});
            if (!seed_only) {
                const toml::value<std::int64_t> s(static_cast<std::int64_t>(seed));
                if (!root_v.get("run")) root_v.insert("run", toml::table{});
                root_v["run"].as_table()->insert_or_assign("seed", s);
                // specimen.seed always: parse_scene takes a [specimen] scene's packing seed from there
                if (toml::table* sp = root_v["specimen"].as_table()) sp->insert_or_assign("seed", s);
            }
            for (const std::string& key : keys)
                if (std::string why = set_existing(root_v, key, value); !why.empty())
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
            v.scene.overrides = command_line;
            v.seed = seed_only ? static_cast<std::uint64_t>(*value.value_exact<std::int64_t>()) : seed;
            st.variants.push_back(std::move(v));
        }
    }
    return st;
}

}  // namespace adem
