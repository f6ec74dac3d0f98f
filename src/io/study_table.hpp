// io/study_table.hpp -- the tidy table of a study (drivers/study.hpp): one row per
// (value, seed, test, quantity), as CSV and as HDF5 (one 1-D dataset per column in /table);
// and a shard's part of it (`study --shard K/N`), the shard file the merge reads.
//
// Shard file DIR/STEM.shard-K-of-N.csv (io/csv.hpp; the stamp as '#' lines before the header):
//   # asphalt-dem study shard
//   # format_version 1
//   # study NAME
//   # shard K of N
//   # variants V              the study's variants (all shards)
//   # rows R                  rows below, so a cut file is refused
//   # study_fnv1a64 H         FNV-1a 64 of the study file's bytes
//   # variants_fnv1a64 H      FNV-1a 64 of every variant's scene text, in order, each ended by
//                             a NUL: the base scene, --quick and --set as run
//   # version V / # commit C / # build B   of the program (core/provenance.hpp)
//   variant,parameter_value,parameter_number,seed,test,quantity,value,unit,status,error
// variant is the index in the table's variant order (0-based); numbers are shortest
// round-trip text (nan and inf as such), so the merge gets back every double exactly.
#pragma once
#include "io/study_file.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace adem {

struct StudyRow {
    std::string parameter_value;
    std::optional<double> parameter_number;
    std::uint64_t seed = 0;
    std::string test, quantity;
    double value = 0.0;
    std::string unit;
    std::string status = "ok";   // "failed": the variant stopped with `error` (study --keep-going); one row, no test
    std::string error;
    std::size_t variant = 0;     // index in Study::variants (not a column of the table)
};

// study,parameter,parameter_value,parameter_number,seed,test,quantity,value,unit,status,error
// (.partial, renamed).
void write_study_csv(const std::filesystem::path& path, const Study& study, const std::vector<StudyRow>& rows);
// The same columns in /table (strings; parameter_number and value doubles, NaN = not a
// number; seed int64), the study file's text as attribute study_text (.partial, renamed).
void write_study_h5(const std::filesystem::path& path, const Study& study, const std::vector<StudyRow>& rows);

// Shard k of n, 1 <= k <= n: the variants of index i with i mod n = k - 1.
struct StudyShard {
    std::size_t k = 1, n = 1;
    bool holds(std::size_t variant_index) const { return variant_index % n == k - 1; }
};

// "K/N", whole numbers with 1 <= K <= N; nullopt for anything else.
std::optional<StudyShard> parse_shard(const std::string& text);

// STEM.shard-K-of-N.csv
std::string shard_file_name(const std::string& stem, StudyShard shard);

// What made a shard: the study, its variants and the program. Two shards merge only when equal.
struct ShardStamp {
    std::string study_checksum;      // FNV-1a 64 (hex) of the study file's text
    std::string variants_checksum;   // FNV-1a 64 (hex) of the variants' scene texts
    std::size_t variants = 0;
    std::string version, commit, build;
};

// The stamp of this study as read, by this program.
ShardStamp shard_stamp(const Study& study);

struct StudyShardFile {
    std::string study;               // the study's name
    StudyShard shard;
    ShardStamp stamp;
    std::vector<StudyRow> rows;      // with their variant index
};

// Writes the shard file (.partial-PID, renamed).
void write_study_shard(const std::filesystem::path& path, const Study& study, StudyShard shard,
                       const std::vector<StudyRow>& rows);
// Reads one; InputError naming the file and the line or field when it is not a whole shard file.
StudyShardFile read_study_shard(const std::filesystem::path& path);

}  // namespace adem
