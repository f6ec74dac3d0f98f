// io/hdf5_file.cpp -- checked HDF5 calls (see hdf5_file.hpp).
#include "io/hdf5_file.hpp"

#include "core/check.hpp"

#include <algorithm>
#include <functional>
#include <numeric>

namespace adem::h5 {

namespace {

// No HDF5 clean-up at exit: it would close again a file whose close failed (a full disk)
// and crash; every file is closed or abandoned (its partial removed) before exit.
[[maybe_unused]] const herr_t no_library_atexit = H5dont_atexit();

// The library prints its error stack to stderr by default; we throw instead. A thread-safe
// HDF5 (Debian's) keeps the error stack, and whether it prints, per thread: so once per
// thread (the variants of `study --jobs N` run on threads).
void quiet_library_errors()
{
    [[maybe_unused]] thread_local const bool once = [] {
        H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
        return true;
    }();
}

herr_t collect_description(unsigned, const H5E_error2_t* e, void* out)
{
    auto& lines = *static_cast<std::vector<std::string>*>(out);
    if (e->desc && *e->desc) {
        std::string d = e->desc;   // a write failure's description spans lines: one line of ours
        std::replace(d.begin(), d.end(), '\n', ' ');
        lines.push_back(std::move(d));
    }
    return 0;
}

// Innermost (most specific) and outermost descriptions of the current error stack.
std::string library_description()
{
    std::vector<std::string> lines;
    H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, collect_description, &lines);
    H5Eclear2(H5E_DEFAULT);
    if (lines.empty()) return "no description from the library";
    if (lines.size() == 1 || lines.front() == lines.back()) return lines.front();
    return lines.back() + ": " + lines.front();
}

}  // namespace

void fail(const char* call, const std::string& subject)
{
    throw Hdf5Error(std::string("HDF5 ") + call + "(" + subject + ") failed: " + library_description());
}

hid_t check_id(hid_t id, const char* call, const std::string& subject)
{
    if (id < 0) fail(call, subject);
    return id;
}

void check_status(herr_t status, const char* call, const std::string& subject)
{
    if (status < 0) fail(call, subject);
}

Id& Id::operator=(Id&& o) noexcept
{
    if (this != &o) {
        reset();
        id_ = o.id_;
        closer_ = o.closer_;
        o.id_ = H5I_INVALID_HID;
    }
    return *this;
}

void Id::close(const char* call, const std::string& subject)
{
    if (!valid()) return;
    const hid_t id = id_;
    id_ = H5I_INVALID_HID;
    check_status(closer_(id), call, subject);
}

void Id::reset() noexcept
{
    if (valid() && closer_) closer_(id_);
    id_ = H5I_INVALID_HID;
}

std::string path_of(hid_t object)
{
    const ssize_t n = H5Iget_name(object, nullptr, 0);
    if (n <= 0) {
        H5Eclear2(H5E_DEFAULT);
        return "?";
    }
    std::string name(static_cast<std::size_t>(n), '\0');
    H5Iget_name(object, name.data(), name.size() + 1);
    return name;
}

namespace {

std::string child_path(hid_t parent, const std::string& name)
{
    const std::string p = path_of(parent);
    return p == "/" ? "/" + name : p + "/" + name;
}

}  // namespace

Id create_file(const std::filesystem::path& path, hsize_t userblock)
{
    quiet_library_errors();
    const std::string s = path.string();
    // SEMI: closing the file fails if an object in it was left open (a leak here).
    Id fapl(check_id(H5Pcreate(H5P_FILE_ACCESS), "H5Pcreate", s), H5Pclose);
    check_status(H5Pset_fclose_degree(fapl.get(), H5F_CLOSE_SEMI), "H5Pset_fclose_degree", s);
    Id fcpl(check_id(H5Pcreate(H5P_FILE_CREATE), "H5Pcreate", s), H5Pclose);
    if (userblock > 0) check_status(H5Pset_userblock(fcpl.get(), userblock), "H5Pset_userblock", s);
    return Id(check_id(H5Fcreate(s.c_str(), H5F_ACC_TRUNC, fcpl.get(), fapl.get()), "H5Fcreate", s), H5Fclose);
}

Id open_file_read_only(const std::filesystem::path& path)
{
    quiet_library_errors();
    const std::string s = path.string();
    return Id(check_id(H5Fopen(s.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), "H5Fopen", s), H5Fclose);
}

void close_file(Id& file, const std::filesystem::path& path)
{
    file.close("H5Fclose", path.string());
}

Id create_group(hid_t parent, const std::string& name, bool track_order)
{
    const std::string where = child_path(parent, name);
    Id gcpl(check_id(H5Pcreate(H5P_GROUP_CREATE), "H5Pcreate", where), H5Pclose);
    if (track_order)
        check_status(H5Pset_link_creation_order(gcpl.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED),
                     "H5Pset_link_creation_order", where);
    return Id(check_id(H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, gcpl.get(), H5P_DEFAULT),
                       "H5Gcreate2", where),
              H5Gclose);
}

void write_dataset(hid_t parent, const std::string& name, hid_t file_type, hid_t memory_type,
                   const void* data, std::size_t count, const std::vector<hsize_t>& dims,
                   const std::optional<std::string>& units)
{
    const std::string where = child_path(parent, name);
    const hsize_t expected = std::accumulate(dims.begin(), dims.end(), hsize_t{1}, std::multiplies<>());
    require(!dims.empty() && expected == count,
            "dataset " + where + ": " + std::to_string(count) + " values do not fill its shape");
    Id space(check_id(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr),
                      "H5Screate_simple", where),
             H5Sclose);
    Id set(check_id(H5Dcreate2(parent, name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT,
                               H5P_DEFAULT),
                    "H5Dcreate2", where),
           H5Dclose);
    if (count > 0)   // H5Dwrite refuses a null buffer even for an empty selection
        check_status(H5Dwrite(set.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "H5Dwrite",
                     where);
    if (units) write_attribute(set.get(), "units", *units);
    set.close("H5Dclose", where);
}

Id create_column(hid_t parent, const std::string& name, hid_t file_type, hsize_t rows,
                 const std::optional<std::string>& units)
{
    const std::string where = child_path(parent, name);
    Id space(check_id(H5Screate_simple(1, &rows, nullptr), "H5Screate_simple", where), H5Sclose);
    Id set(check_id(H5Dcreate2(parent, name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                    "H5Dcreate2", where),
           H5Dclose);
    if (units) write_attribute(set.get(), "units", *units);
    return set;
}

void write_rows(hid_t column, hid_t memory_type, hsize_t first, hsize_t count, const void* data)
{
    if (count == 0) return;
    const std::string where = path_of(column);
    Id file_space(check_id(H5Dget_space(column), "H5Dget_space", where), H5Sclose);
    check_status(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, &first, nullptr, &count, nullptr),
                 "H5Sselect_hyperslab", where);
    Id memory(check_id(H5Screate_simple(1, &count, nullptr), "H5Screate_simple", where), H5Sclose);
    check_status(H5Dwrite(column, memory_type, memory.get(), file_space.get(), H5P_DEFAULT, data), "H5Dwrite", where);
}

namespace {

void write_scalar_attribute(hid_t object, const std::string& name, hid_t file_type, hid_t memory_type,
                            const void* value)
{
    const std::string where = path_of(object) + "@" + name;
    Id space(check_id(H5Screate(H5S_SCALAR), "H5Screate", where), H5Sclose);
    Id attr(check_id(H5Acreate2(object, name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                     "H5Acreate2", where),
            H5Aclose);
    check_status(H5Awrite(attr.get(), memory_type, value), "H5Awrite", where);
    attr.close("H5Aclose", where);
}

}  // namespace

void write_attribute(hid_t object, const std::string& name, double value)
{
    write_scalar_attribute(object, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value);
}

void write_attribute(hid_t object, const std::string& name, std::int64_t value)
{
    write_scalar_attribute(object, name, H5T_STD_I64LE, H5T_NATIVE_INT64, &value);
}

void write_attribute(hid_t object, const std::string& name, const std::string& value)
{
    // Variable length: no 64 KiB object-header limit for a long scene text.
    const std::string where = path_of(object) + "@" + name;
    Id type(check_id(H5Tcopy(H5T_C_S1), "H5Tcopy", where), H5Tclose);
    check_status(H5Tset_size(type.get(), H5T_VARIABLE), "H5Tset_size", where);
    check_status(H5Tset_cset(type.get(), H5T_CSET_UTF8), "H5Tset_cset", where);
    const char* text = value.c_str();
    write_scalar_attribute(object, name, type.get(), type.get(), &text);
}

void write_attribute(hid_t object, const std::string& name, std::uint64_t value)
{
    write_scalar_attribute(object, name, H5T_STD_U64LE, H5T_NATIVE_UINT64, &value);
}

void write_scalar(hid_t parent, const std::string& name, hid_t file_type, hid_t memory_type,
                  const void* value, const std::optional<std::string>& units)
{
    const std::string where = child_path(parent, name);
    Id space(check_id(H5Screate(H5S_SCALAR), "H5Screate", where), H5Sclose);
    Id set(check_id(H5Dcreate2(parent, name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT,
                               H5P_DEFAULT),
                    "H5Dcreate2", where),
           H5Dclose);
    check_status(H5Dwrite(set.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, value), "H5Dwrite", where);
    if (units) write_attribute(set.get(), "units", *units);
    set.close("H5Dclose", where);
}

namespace {

Id utf8_string_type(const std::string& where)
{
    Id type(check_id(H5Tcopy(H5T_C_S1), "H5Tcopy", where), H5Tclose);
    check_status(H5Tset_size(type.get(), H5T_VARIABLE), "H5Tset_size", where);
    check_status(H5Tset_cset(type.get(), H5T_CSET_UTF8), "H5Tset_cset", where);
    return type;
}

}  // namespace

void write_strings(hid_t parent, const std::string& name, const std::vector<std::string>& values,
                   const std::optional<std::string>& units)
{
    const std::string where = child_path(parent, name);
    Id type = utf8_string_type(where);
    std::vector<const char*> text;
    text.reserve(values.size());
    for (const std::string& v : values) text.push_back(v.c_str());
    const hsize_t dims[1] = {values.size()};
    Id space(check_id(H5Screate_simple(1, dims, nullptr), "H5Screate_simple", where), H5Sclose);
    Id set(check_id(H5Dcreate2(parent, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT,
                               H5P_DEFAULT),
                    "H5Dcreate2", where),
           H5Dclose);
    if (!text.empty())
        check_status(H5Dwrite(set.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, text.data()), "H5Dwrite",
                     where);
    if (units) write_attribute(set.get(), "units", *units);
    set.close("H5Dclose", where);
}

void write_meaning(hid_t parent, const std::string& name, const std::string& meaning)
{
    const std::string where = child_path(parent, name);
    Id object(check_id(H5Oopen(parent, name.c_str(), H5P_DEFAULT), "H5Oopen", where), H5Oclose);
    write_attribute(object.get(), "meaning", meaning);
    object.close("H5Oclose", where);
}

Id open_group(hid_t parent, const std::string& name)
{
    const std::string where = child_path(parent, name);
    return Id(check_id(H5Gopen2(parent, name.c_str(), H5P_DEFAULT), "H5Gopen2", where), H5Gclose);
}

bool exists(hid_t parent, const std::string& path)
{
    // Each prefix "a", "a/b", ... in turn: H5Lexists fails on a missing intermediate group.
    for (std::size_t end = path.find('/');; end = path.find('/', end + 1)) {
        const std::string prefix = path.substr(0, end);
        const htri_t e = H5Lexists(parent, prefix.c_str(), H5P_DEFAULT);
        if (e < 0) fail("H5Lexists", child_path(parent, prefix));
        if (e == 0) return false;
        if (end == std::string::npos) return true;
    }
}

bool has_attribute(hid_t object, const std::string& name)
{
    const htri_t e = H5Aexists(object, name.c_str());
    if (e < 0) fail("H5Aexists", path_of(object) + "@" + name);
    return e > 0;
}

DatasetInfo dataset_info(hid_t parent, const std::string& name)
{
    const std::string where = child_path(parent, name);
    Id set(check_id(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), "H5Dopen2", where), H5Dclose);
    Id space(check_id(H5Dget_space(set.get()), "H5Dget_space", where), H5Sclose);
    Id type(check_id(H5Dget_type(set.get()), "H5Dget_type", where), H5Tclose);
    const int rank = H5Sget_simple_extent_ndims(space.get());
    if (rank < 0) fail("H5Sget_simple_extent_ndims", where);
    DatasetInfo info;
    info.dims.resize(static_cast<std::size_t>(rank));
    if (rank > 0 && H5Sget_simple_extent_dims(space.get(), info.dims.data(), nullptr) < 0)
        fail("H5Sget_simple_extent_dims", where);
    info.type_class = H5Tget_class(type.get());
    if (info.type_class == H5T_NO_CLASS) fail("H5Tget_class", where);
    info.type_size = H5Tget_size(type.get());
    return info;
}

void read_dataset(hid_t parent, const std::string& name, hid_t memory_type, void* data, std::size_t count)
{
    const std::string where = child_path(parent, name);
    const DatasetInfo info = dataset_info(parent, name);
    std::size_t stored = 1;
    for (hsize_t d : info.dims) stored *= static_cast<std::size_t>(d);
    if (stored != count)
        throw Hdf5Error("dataset " + where + " holds " + std::to_string(stored) + " values, expected "
                        + std::to_string(count));
    const H5T_class_t want = H5Tget_class(memory_type);
    if (info.type_class != want)
        throw Hdf5Error("dataset " + where + " has the wrong element type (class "
                        + std::to_string(static_cast<int>(info.type_class)) + ", expected "
                        + std::to_string(static_cast<int>(want)) + ")");
    if (count == 0) return;
    Id set(check_id(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), "H5Dopen2", where), H5Dclose);
    check_status(H5Dread(set.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "H5Dread", where);
}

std::vector<std::string> read_strings(hid_t parent, const std::string& name)
{
    const std::string where = child_path(parent, name);
    const DatasetInfo info = dataset_info(parent, name);
    if (info.dims.size() != 1 || info.type_class != H5T_STRING)
        throw Hdf5Error("dataset " + where + " is not a one-dimensional string dataset");
    std::vector<char*> text(static_cast<std::size_t>(info.dims[0]), nullptr);
    std::vector<std::string> out;
    if (text.empty()) return out;
    Id set(check_id(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), "H5Dopen2", where), H5Dclose);
    Id type = utf8_string_type(where);
    Id space(check_id(H5Dget_space(set.get()), "H5Dget_space", where), H5Sclose);
    check_status(H5Dread(set.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, text.data()), "H5Dread", where);
    out.reserve(text.size());
    for (const char* t : text) out.emplace_back(t ? t : "");
    check_status(H5Dvlen_reclaim(type.get(), space.get(), H5P_DEFAULT, text.data()), "H5Dvlen_reclaim", where);
    return out;
}

namespace {

void read_scalar_attribute(hid_t object, const std::string& name, hid_t memory_type, void* value)
{
    const std::string where = path_of(object) + "@" + name;
    Id attr(check_id(H5Aopen(object, name.c_str(), H5P_DEFAULT), "H5Aopen", where), H5Aclose);
    Id space(check_id(H5Aget_space(attr.get()), "H5Aget_space", where), H5Sclose);
    Id type(check_id(H5Aget_type(attr.get()), "H5Aget_type", where), H5Tclose);
    if (H5Sget_simple_extent_npoints(space.get()) != 1 || H5Tget_class(type.get()) != H5Tget_class(memory_type))
        throw Hdf5Error("attribute " + where + " is not a scalar of the expected type");
    check_status(H5Aread(attr.get(), memory_type, value), "H5Aread", where);
}

}  // namespace

double read_double_attribute(hid_t object, const std::string& name)
{
    double v = 0.0;
    read_scalar_attribute(object, name, H5T_NATIVE_DOUBLE, &v);
    return v;
}

std::int64_t read_int_attribute(hid_t object, const std::string& name)
{
    std::int64_t v = 0;
    read_scalar_attribute(object, name, H5T_NATIVE_INT64, &v);
    return v;
}

std::uint64_t read_uint_attribute(hid_t object, const std::string& name)
{
    std::uint64_t v = 0;
    read_scalar_attribute(object, name, H5T_NATIVE_UINT64, &v);
    return v;
}

std::string read_string_attribute(hid_t object, const std::string& name)
{
    const std::string where = path_of(object) + "@" + name;
    Id type = utf8_string_type(where);
    char* text = nullptr;
    read_scalar_attribute(object, name, type.get(), &text);
    std::string out = text ? text : "";
    Id space(check_id(H5Screate(H5S_SCALAR), "H5Screate", where), H5Sclose);
    check_status(H5Dvlen_reclaim(type.get(), space.get(), H5P_DEFAULT, &text), "H5Dvlen_reclaim", where);
    return out;
}

}  // namespace adem::h5
