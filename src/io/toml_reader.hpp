// io/toml_reader.hpp -- reading TOML input files (scenes, studies) the house way: every
// problem collected, one line each naming the file, the key path, the value and what is
// allowed (core/check.hpp InputError); unknown keys are errors, with the nearest known key
// as a hint; every number is read with its unit, which is remembered by key path.
#pragma once
#include "core/check.hpp"
#include "core/types.hpp"
#include "io/text_file.hpp"

#include <toml++/toml.h>

#include <filesystem>
#include <functional>
#include <initializer_list>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace adem {

// Parses TOML text; a syntax error is an InputError naming the line and column.
toml::table parse_toml(const std::string& text, const std::string& path_for_messages);

// A string in double quotes, control characters as \xNN (a message stays one line).
std::string quoted_text(const std::string& s);

// A node as it appears in a message: strings quoted, numbers shortest round-trip, arrays
// inline, tables as {...}.
std::string node_text(const toml::node& n);

// A value as a label: strings unquoted unless `quote_strings`, arrays and inline tables
// written out ({ k = v, ... }).
std::string value_text(const toml::node& n, bool quote_strings);

// Collects every problem; reads typed values with their constraints. finish() throws the
// InputError listing them all.
class TomlReader {
public:
    explicit TomlReader(std::string file) : file_(std::move(file)) {}

    void problem(const std::string& field, const std::string& value, const std::string& allowed);
    void finish() const;
    bool ok() const { return problems_.empty(); }
    std::size_t count() const { return problems_.size(); }   // problems so far
    // Whether a problem was reported at `path` or inside it ("boundary" holds "boundary[0].fixed"):
    // a check that refers to what is there stays quiet, so one mistake is one line.
    bool reported(const std::string& path) const;
    // The unit of every number read so far, by key path ("bonds.kelvin_modulus" -> "Pa").
    const std::map<std::string, std::string>& units() const { return units_; }

    // Unknown keys are errors, with the nearest known key as a hint.
    void known_keys(const toml::table& t, const std::string& path, const std::vector<std::string>& keys);

    static std::string join(const std::string& path, const std::string& key);

    // A number; `rule` returns the empty string when the value is allowed.
    std::optional<double> number(const toml::table& t, const std::string& path, const char* key,
                                 bool required, const std::string& unit,
                                 const std::function<std::string(double)>& rule = {});

    // An integer in [min_value, max_value]; the default maximum is what an `int` field holds, so
    // no value is narrowed on its way into the World.
    std::optional<std::int64_t> integer(const toml::table& t, const std::string& path, const char* key,
                                        bool required, std::int64_t min_value,
                                        std::int64_t max_value = std::numeric_limits<int>::max());

    std::optional<bool> boolean(const toml::table& t, const std::string& path, const char* key);

    std::optional<std::string> text(const toml::table& t, const std::string& path, const char* key,
                                    bool required);

    // One of a fixed set of names.
    std::optional<std::string> choice(const toml::table& t, const std::string& path, const char* key,
                                      bool required, const std::vector<std::string>& known);

    std::optional<Vec3> vector3(const toml::table& t, const std::string& path, const char* key,
                                bool required, const std::string& unit);

    // A list of finite numbers [x0, x1, ...] (at least one).
    std::optional<std::vector<double>> numbers(const toml::table& t, const std::string& path, const char* key,
                                               bool required, const std::string& unit);

    const toml::table* table(const toml::table& t, const std::string& path, const char* key, bool required);

    // An array of tables ([[key]]); empty when absent.
    std::vector<const toml::table*> tables(const toml::table& t, const std::string& path, const char* key);

private:
    std::string file_;
    std::vector<Problem> problems_;
    std::map<std::string, std::string> units_;
};

// Why `name` cannot be one component of a file path, or "" when it can: names that become
// file names (scene.name, output.stem, [[test]] name, study.name) are non-empty, at most
// max_file_name_bytes bytes, not "." or "..", without '/', '\\', ':', NUL or control
// characters, so a result is always written inside the output directory.
constexpr std::size_t max_file_name_bytes = 200;
std::string file_name_rule(const std::string& name);

// Sets the node at key path `path` ("a.b[2].c", as in messages) of `root` to `value`, fitted
// to the type of the node it replaces (an integer for a float key becomes a float). With
// `create`, a missing last key (and missing tables before it) is added; else every step must
// exist. Returns "" or what is wrong.
std::string set_at(toml::table& root, const std::string& path, const toml::node& value, bool create);

}  // namespace adem
