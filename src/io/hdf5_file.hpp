// io/hdf5_file.hpp -- a thin RAII layer over the HDF5 C API (private to io/).
//
// Every HDF5 call is checked; a failure throws Hdf5Error naming the call, the
// object (file path or HDF5 path) and the library's own description. HDF5's
// automatic error printing is switched off the first time this layer is used,
// since the exception carries the message instead.
// Stored types are little-endian IEEE doubles and fixed-width integers, so a
// file reads the same on any machine.
#pragma once
#include <hdf5.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace adem::h5 {

class Hdf5Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Throws Hdf5Error: "HDF5 <call>(<subject>) failed: <library description>".
[[noreturn]] void fail(const char* call, const std::string& subject);
hid_t check_id(hid_t id, const char* call, const std::string& subject);
void check_status(herr_t status, const char* call, const std::string& subject);

// One open identifier, closed with its H5*close function.
class Id {
public:
    using Closer = herr_t (*)(hid_t);
    Id() = default;
    Id(hid_t id, Closer closer) : id_(id), closer_(closer) {}
    ~Id() { reset(); }
    Id(Id&& o) noexcept : id_(o.id_), closer_(o.closer_) { o.id_ = H5I_INVALID_HID; }
    Id& operator=(Id&& o) noexcept;
    Id(const Id&) = delete;
    Id& operator=(const Id&) = delete;

    hid_t get() const { return id_; }
    bool valid() const { return id_ >= 0; }
    void close(const char* call, const std::string& subject);   // checked
    void reset() noexcept;                                       // unchecked (unwinding)

private:
    hid_t id_ = H5I_INVALID_HID;
    Closer closer_ = nullptr;
};

// HDF5 path of an open object, e.g. "/snapshots/100/balls"; "?" if unknown.
std::string path_of(hid_t object);

// Truncates; `userblock` bytes (0, or a power of two >= 512) at the start of the file are
// left to the caller (HDF5 ignores them).
Id create_file(const std::filesystem::path& path, hsize_t userblock = 0);
Id open_file_read_only(const std::filesystem::path& path);
void close_file(Id& file, const std::filesystem::path& path);

// A group; track_order keeps the creation order of its members for readers.
Id create_group(hid_t parent, const std::string& name, bool track_order = false);

// Element types written by this layer: file type (little-endian) and memory type.
template <class T> struct Element;
template <> struct Element<double> {
    static hid_t file() { return H5T_IEEE_F64LE; }
    static hid_t memory() { return H5T_NATIVE_DOUBLE; }
};
template <> struct Element<std::int32_t> {
    static hid_t file() { return H5T_STD_I32LE; }
    static hid_t memory() { return H5T_NATIVE_INT32; }
};
template <> struct Element<std::int64_t> {
    static hid_t file() { return H5T_STD_I64LE; }
    static hid_t memory() { return H5T_NATIVE_INT64; }
};
template <> struct Element<std::uint64_t> {
    static hid_t file() { return H5T_STD_U64LE; }
    static hid_t memory() { return H5T_NATIVE_UINT64; }
};
template <> struct Element<std::uint8_t> {
    static hid_t file() { return H5T_STD_U8LE; }
    static hid_t memory() { return H5T_NATIVE_UINT8; }
};

// A contiguous dataset of shape `dims` (row-major), holding data.size() = prod(dims)
// values. `units`, when given (even blank), goes into a string attribute "units".
void write_dataset(hid_t parent, const std::string& name, hid_t file_type, hid_t memory_type,
                   const void* data, std::size_t count, const std::vector<hsize_t>& dims,
                   const std::optional<std::string>& units);

template <class T>
void write_dataset(hid_t parent, const std::string& name, std::span<const T> data,
                   const std::vector<hsize_t>& dims, const std::optional<std::string>& units = std::nullopt)
{
    write_dataset(parent, name, Element<T>::file(), Element<T>::memory(), data.data(), data.size(),
                  dims, units);
}

// A 1-D dataset of `rows` values written piece by piece with write_rows (a history streamed
// from disk); `units` as for write_dataset.
Id create_column(hid_t parent, const std::string& name, hid_t file_type, hsize_t rows,
                 const std::optional<std::string>& units);
void write_rows(hid_t column, hid_t memory_type, hsize_t first, hsize_t count, const void* data);

// Scalar attributes on an open object; strings are variable-length UTF-8.
void write_attribute(hid_t object, const std::string& name, double value);
void write_attribute(hid_t object, const std::string& name, std::int64_t value);
void write_attribute(hid_t object, const std::string& name, const std::string& value);

void write_attribute(hid_t object, const std::string& name, std::uint64_t value);

// A string attribute "meaning" on the object (dataset or group) at `name` below parent: what
// it holds in words, its sign convention, its codes.
void write_meaning(hid_t parent, const std::string& name, const std::string& meaning);

// A scalar (rank-0) dataset holding one value; `units` as for write_dataset.
void write_scalar(hid_t parent, const std::string& name, hid_t file_type, hid_t memory_type,
                  const void* value, const std::optional<std::string>& units);

// A one-dimensional dataset of variable-length UTF-8 strings.
void write_strings(hid_t parent, const std::string& name, const std::vector<std::string>& values,
                   const std::optional<std::string>& units = std::nullopt);

// --- Reading ---------------------------------------------------------------------------

// Opens a group (relative paths "a/b" allowed).
Id open_group(hid_t parent, const std::string& name);

// Whether the relative path "a/b/c" names an object below parent (every link is checked,
// so a missing intermediate group gives false, not an error).
bool exists(hid_t parent, const std::string& path);
bool has_attribute(hid_t object, const std::string& name);

// Shape (empty for a scalar) and stored element type of a dataset.
struct DatasetInfo {
    std::vector<hsize_t> dims;
    H5T_class_t type_class = H5T_NO_CLASS;
    std::size_t type_size = 0;     // bytes per element in the file
};
DatasetInfo dataset_info(hid_t parent, const std::string& name);

// Reads the whole dataset into `data`, which holds `count` elements of memory_type;
// count must equal the number of stored elements, and the stored type must be of the
// memory type's class (no silent float <-> integer conversion).
void read_dataset(hid_t parent, const std::string& name, hid_t memory_type, void* data, std::size_t count);

template <class T>
std::vector<T> read_dataset(hid_t parent, const std::string& name, std::vector<hsize_t>* dims = nullptr)
{
    const DatasetInfo info = dataset_info(parent, name);
    std::size_t count = 1;
    for (hsize_t d : info.dims) count *= static_cast<std::size_t>(d);
    std::vector<T> out(count);
    read_dataset(parent, name, Element<T>::memory(), out.data(), count);
    if (dims) *dims = info.dims;
    return out;
}

// A one-dimensional dataset of strings (as written by write_strings).
std::vector<std::string> read_strings(hid_t parent, const std::string& name);

// Scalar attributes (as written by write_attribute).
double read_double_attribute(hid_t object, const std::string& name);
std::int64_t read_int_attribute(hid_t object, const std::string& name);
std::uint64_t read_uint_attribute(hid_t object, const std::string& name);
std::string read_string_attribute(hid_t object, const std::string& name);

}  // namespace adem::h5
