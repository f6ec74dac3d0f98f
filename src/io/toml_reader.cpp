// io/toml_reader.cpp -- see toml_reader.hpp.
#include "io/toml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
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

// A string in double quotes, control characters as \xNN, so a message stays one line.
std::string quoted_text(const std::string& s)
{
    std::string out = "\"";
    for (const char c : s) {
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
            char hex[8];
            std::snprintf(hex, sizeof hex, "\\x%02x", static_cast<unsigned char>(c));
            out += hex;
        } else {
            out += c;
        }
    }
    return out + "\"";
}

std::string node_text(const toml::node& n)
{
    std::ostringstream out;
    if (auto s = n.as_string()) out << quoted_text(s->get());
    else if (auto d = n.as_floating_point()) out << format_number(d->get());
    else if (auto i = n.as_integer()) out << i->get();
    else if (auto b = n.as_boolean()) out << (b->get() ? "true" : "false");
    else if (n.is_array()) {   // toml++ breaks some arrays (one holding nan) over lines: one line here
        std::ostringstream a;
        a << toml::toml_formatter(*n.as_array(), toml::format_flags::none);
        const std::string text = a.str();
        for (std::size_t i = 0; i < text.size(); ++i) {
            if (text[i] != '\n') {
                out << text[i];
                continue;
            }
            out << ' ';
            while (i + 1 < text.size() && (text[i + 1] == ' ' || text[i + 1] == '\t')) ++i;
        }
    }
    else if (n.is_table()) out << "{...}";
    return out.str();
}

// Collects every problem; reads typed values with their constraints.
std::string value_text(const toml::node& n, bool quote_strings)
{
    std::ostringstream out;
    if (auto s = n.as_string()) out << (quote_strings ? quoted_text(s->get()) : s->get());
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

void TomlReader::known_keys(const toml::table& t, const std::string& path, const std::vector<std::string>& keys)
{
    for (auto&& [k, v] : t) {
        const std::string key(k.str());
        bool found = false;
        std::string best;
        std::size_t best_d = 3;
        for (const std::string& known : keys) {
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
                                    bool required, std::int64_t min_value, std::int64_t max_value)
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
    if (i->get() < min_value || i->get() > max_value) {
        problem(join(path, key), node_text(*n),
                "must be an integer in [" + std::to_string(min_value) + ", " + std::to_string(max_value) + "]");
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
    const bool all_tables = a && std::all_of(a->begin(), a->end(), [](const toml::node& e) { return e.is_table(); });
    if (!all_tables) {   // one line for the array, not one per element
        problem(join(path, key), node_text(*n), "must be an array of tables [[" + join(path, key) + "]]");
        return out;
    }
    for (std::size_t i = 0; i < a->size(); ++i) out.push_back(a->get(i)->as_table());
    return out;
}

bool TomlReader::reported(const std::string& path) const
{
    return std::any_of(problems_.begin(), problems_.end(), [&](const Problem& p) {
        return p.field == path || p.field.starts_with(path + ".") || p.field.starts_with(path + "[");
    });
}

std::string file_name_rule(const std::string& name)
{
    if (name.empty()) return "must not be empty (it names a file)";
    if (name.size() > max_file_name_bytes)
        return "must be at most " + std::to_string(max_file_name_bytes) + " bytes (it names a file)";
    if (name == "." || name == "..") return "must not be \".\" or \"..\" (it names a file)";
    for (const char c : name)
        if (c == '/' || c == '\\' || c == ':' || static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
            return "must be one file name: no '/', '\\', ':', NUL or control characters";
    return "";
}

namespace {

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
            if (digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) return {};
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
void put_fitted(const toml::node* old, const toml::node& value, Put&& put)
{
    constexpr double int64_range = 9.2e18;   // below 2^63: the cast is exact and defined
    if (old && old->is_floating_point() && value.is_integer())
        put(toml::value<double>(static_cast<double>(value.as_integer()->get())));
    else if (const auto* d = value.as_floating_point(); old && old->is_integer() && d && std::floor(d->get()) == d->get()
                                                         && std::abs(d->get()) < int64_range)
        put(toml::value<std::int64_t>(static_cast<std::int64_t>(d->get())));
    else value.visit([&](auto&& v) { put(v); });
}

}  // namespace

std::string set_at(toml::table& root, const std::string& path, const toml::node& value, bool create)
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
        if (!n && create && !s.index) {
            if (last) {
                put_fitted(nullptr, value, [&](auto&& v) { table->insert_or_assign(s.key, v); });
                return "";
            }
            n = table->insert_or_assign(s.key, toml::table{}).first->second.as_table();
        }
        if (!n) return "the scene has no " + here + (where.empty() ? "" : " (no key " + s.key + " in [" + where + "])");
        if (s.index) {
            toml::array* a = n->as_array();
            if (!a) return here + " is not an array: drop [" + std::to_string(*s.index) + "]";
            if (*s.index >= a->size())
                return here + " has " + std::to_string(a->size()) + " element(s): index " + std::to_string(*s.index) +
                       " is out of range";
            toml::node* e = a->get(*s.index);
            if (last) {
                const auto pos = a->cbegin() + static_cast<std::ptrdiff_t>(*s.index);
                put_fitted(e, value, [&](auto&& v) { a->replace(pos, v); });
                return "";
            }
            table = e->as_table();
            if (!table) return here + "[" + std::to_string(*s.index) + "] is not a table";
            where = here + "[" + std::to_string(*s.index) + "]";
            continue;
        }
        if (last) {
            put_fitted(n, value, [&](auto&& v) { table->insert_or_assign(s.key, v); });
            return "";
        }
        table = n->as_table();
        if (!table) return here + " is not a table";
        where = here;
    }
    return "";
}

}  // namespace adem
