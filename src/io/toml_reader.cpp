// io/toml_reader.cpp -- see toml_reader.hpp.
#include "io/toml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace adem {

toml::table parse_toml(const std::string& text, const std::string& path)
{
    try {
        return toml::parse(text, path);
    } catch (const toml::parse_error& e) {
        std::ostringstream where;
        where << "line " << e.source().begin.line << ", column " << e.source().begin.column;
        throw InputError(path, {{"(syntax)", where.str(), std::string(e.description())}});
    }
}

namespace {

std::size_t edit_distance(const std::string& a, const std::string& b)
{
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diag = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] != b[j - 1])});
            diag = up;
        }
    }
    return row[b.size()];
}

}  // namespace

std::string node_text(const toml::node& n)
{
    std::ostringstream out;
    if (auto s = n.as_string()) out << '"' << s->get() << '"';
    else if (auto d = n.as_floating_point()) out << format_number(d->get());
    else if (auto i = n.as_integer()) out << i->get();
    else if (auto b = n.as_boolean()) out << (b->get() ? "true" : "false");
    else if (n.is_array()) out << toml::toml_formatter(*n.as_array(), toml::format_flags::none);
    else if (n.is_table()) out << "{...}";
    return out.str();
}

// Collects every problem; reads typed values with their constraints.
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

void TomlReader::problem(const std::string& field, const std::string& value, const std::string& allowed)
{
    problems_.push_back({field, value, allowed});
}

void TomlReader::finish() const
{
    if (!problems_.empty()) throw InputError(file_, problems_);
}

void TomlReader::known_keys(const toml::table& t, const std::string& path, std::initializer_list<const char*> keys)
{
    for (auto&& [k, v] : t) {
        const std::string key(k.str());
        bool found = false;
        std::string best;
        std::size_t best_d = 3;
        for (const char* known : keys) {
            if (key == known) found = true;
            const std::size_t d = edit_distance(key, known);
            if (d < best_d) { best_d = d; best = known; }
        }
        if (!found)
            problem(join(path, key), node_text(v),
                    best.empty() ? "unknown key" : "unknown key (did you mean \"" + best + "\"?)");
    }
}

std::string TomlReader::join(const std::string& path, const std::string& key)
{
    return path.empty() ? key : path + "." + key;
}

std::optional<double> TomlReader::number(const toml::table& t, const std::string& path, const char* key,
                             bool required, const std::string& unit,
                             const std::function<std::string(double)>& rule)
{
    const toml::node* n = t.get(key);
    if (!n) {
        if (required) problem(join(path, key), "", "missing; required [" + unit + "]");
        return std::nullopt;
    }
    units_[join(path, key)] = unit;
    std::optional<double> v;
    if (auto d = n->as_floating_point()) v = d->get();
    else if (auto i = n->as_integer()) v = static_cast<double>(i->get());
    if (!v) {
        problem(join(path, key), node_text(*n), "must be a number [" + unit + "]");
        return std::nullopt;
    }
    if (!std::isfinite(*v)) {
        problem(join(path, key), node_text(*n), "must be finite [" + unit + "]");
        return std::nullopt;
    }
    if (rule) {
        const std::string why = rule(*v);
        if (!why.empty()) {
            problem(join(path, key), node_text(*n), why + " [" + unit + "]");
            return std::nullopt;
        }
    }
    return v;
}

std::optional<std::int64_t> TomlReader::integer(const toml::table& t, const std::string& path, const char* key,
                                    bool required, std::int64_t min_value)
{
    const toml::node* n = t.get(key);
    if (!n) {
        if (required) problem(join(path, key), "", "missing; required (integer)");
        return std::nullopt;
    }
    auto i = n->as_integer();
    if (!i) {
        problem(join(path, key), node_text(*n), "must be an integer");
        return std::nullopt;
    }
    if (i->get() < min_value) {
        problem(join(path, key), node_text(*n), "must be >= " + std::to_string(min_value));
        return std::nullopt;
    }
    return i->get();
}

std::optional<bool> TomlReader::boolean(const toml::table& t, const std::string& path, const char* key)
{
    const toml::node* n = t.get(key);
    if (!n) return std::nullopt;
    if (auto b = n->as_boolean()) return b->get();
    problem(join(path, key), node_text(*n), "must be true or false");
    return std::nullopt;
}

std::optional<std::string> TomlReader::text(const toml::table& t, const std::string& path, const char* key,
                                bool required)
{
    const toml::node* n = t.get(key);
    if (!n) {
        if (required) problem(join(path, key), "", "missing; required (string)");
        return std::nullopt;
    }
    if (auto s = n->as_string()) return s->get();
    problem(join(path, key), node_text(*n), "must be a string");
    return std::nullopt;
}

std::optional<std::string> TomlReader::choice(const toml::table& t, const std::string& path, const char* key,
                                  bool required, const std::vector<std::string>& known)
{
    auto s = text(t, path, key, required);
    if (!s) return s;
    if (std::find(known.begin(), known.end(), *s) != known.end()) return s;
    std::string list;
    for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
    problem(join(path, key), "\"" + *s + "\"", "unknown; known: " + list);
    return std::nullopt;
}

std::optional<Vec3> TomlReader::vector3(const toml::table& t, const std::string& path, const char* key,
                            bool required, const std::string& unit)
{
    const toml::node* n = t.get(key);
    if (!n) {
        if (required) problem(join(path, key), "", "missing; required: [x, y, z] [" + unit + "]");
        return std::nullopt;
    }
    const toml::array* a = n->as_array();
    Vec3 v;
    bool good = a && a->size() == 3;
    for (std::size_t i = 0; good && i < 3; ++i) {
        const toml::node& e = *a->get(i);
        if (auto d = e.as_floating_point()) v[i] = d->get();
        else if (auto k = e.as_integer()) v[i] = static_cast<double>(k->get());
        else good = false;
        good = good && std::isfinite(v[i]);
    }
    if (!good) {
        problem(join(path, key), node_text(*n), "must be three finite numbers [x, y, z] [" + unit + "]");
        return std::nullopt;
    }
    return v;
}

std::optional<std::vector<double>> TomlReader::numbers(const toml::table& t, const std::string& path, const char* key,
                                           bool required, const std::string& unit)
{
    const toml::node* n = t.get(key);
    if (!n) {
        if (required) problem(join(path, key), "", "missing; required: a list of numbers [" + unit + "]");
        return std::nullopt;
    }
    const toml::array* a = n->as_array();
    std::vector<double> v;
    bool good = a && !a->empty();
    for (std::size_t i = 0; good && i < a->size(); ++i) {
        const toml::node& e = *a->get(i);
        if (auto d = e.as_floating_point()) v.push_back(d->get());
        else if (auto k = e.as_integer()) v.push_back(static_cast<double>(k->get()));
        else good = false;
        good = good && std::isfinite(v.back());
    }
    if (!good) {
        problem(join(path, key), node_text(*n), "must be a non-empty list of finite numbers [" + unit + "]");
        return std::nullopt;
    }
    return v;
}

const toml::table* TomlReader::table(const toml::table& t, const std::string& path, const char* key, bool required)
{
    const toml::node* n = t.get(key);
    if (!n) {
        if (required) problem(join(path, key), "", "missing; required table [" + join(path, key) + "]");
        return nullptr;
    }
    if (auto tt = n->as_table()) return tt;
    problem(join(path, key), node_text(*n), "must be a table");
    return nullptr;
}

std::vector<const toml::table*> TomlReader::tables(const toml::table& t, const std::string& path, const char* key)
{
    std::vector<const toml::table*> out;
    const toml::node* n = t.get(key);
    if (!n) return out;
    const toml::array* a = n->as_array();
    if (!a) {
        problem(join(path, key), node_text(*n), "must be an array of tables [[" + join(path, key) + "]]");
        return out;
    }
    for (std::size_t i = 0; i < a->size(); ++i) {
        if (auto tt = a->get(i)->as_table()) out.push_back(tt);
        else problem(join(path, key) + "[" + std::to_string(i) + "]", node_text(*a->get(i)), "must be a table");
    }
    return out;
}

}  // namespace adem
