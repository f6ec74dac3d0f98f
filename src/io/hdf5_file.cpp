// io/hdf5_file.cpp -- checked HDF5 calls (see hdf5_file.hpp).
#include "io/hdf5_file.hpp"

#include "core/check.hpp"

#include <functional>
#include <numeric>

namespace adem::h5 {

namespace {

// The library prints its error stack to stderr by default; we throw instead.
void quiet_library_errors()
{
    static const bool done = [] {
        H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
        return true;
    }();
    (void)done;
}

herr_t collect_description(unsigned, const H5E_error2_t* e, void* out)
{
    auto& lines = *static_cast<std::vector<std::string>*>(out);
    if (e->desc && *e->desc) lines.emplace_back(e->desc);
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

Id create_file(const std::filesystem::path& path)
{
    quiet_library_errors();
    const std::string s = path.string();
    // SEMI: closing the file fails if an object in it was left open (a leak here).
    Id fapl(check_id(H5Pcreate(H5P_FILE_ACCESS), "H5Pcreate", s), H5Pclose);
    check_status(H5Pset_fclose_degree(fapl.get(), H5F_CLOSE_SEMI), "H5Pset_fclose_degree", s);
    return Id(check_id(H5Fcreate(s.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()), "H5Fcreate", s),
              H5Fclose);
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

}  // namespace adem::h5
