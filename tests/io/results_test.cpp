// Result files (io/results.hpp, paper/output-format.md): the HDF5 layout read back through
// the HDF5 C API, the CSV history, the XDMF index ParaView reads, and the
// .partial discipline. Storage is exact: an IEEE binary64 written as
// H5T_IEEE_F64LE, or printed with 17 significant digits, reads back to the same
// bits, so every comparison here is bitwise (tolerance 0) unless noted.
#include "specimen/bonding.hpp"
#include "engine/step.hpp"
#include "io/results.hpp"
#include "io/hdf5_file.hpp"
#include "io/output_files.hpp"
#include "support/burgers_support.hpp"

#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <bit>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <random>
#include <set>
#include <sstream>

namespace adem {
namespace {

namespace fs = std::filesystem;

// ---------------------------------------------------------------- fixtures

// A fresh directory per test, removed afterwards.
class OutputDir {
public:
    OutputDir()
    {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        path_ = fs::temp_directory_path()
              / ("adem_output_" + std::to_string(::getpid()) + "_" + info->test_suite_name() + "_"
                 + info->name());
        fs::remove_all(path_);
        fs::create_directories(path_);
    }
    ~OutputDir() { fs::remove_all(path_); }
    const fs::path& path() const { return path_; }

private:
    fs::path path_;
};

// Four balls in an L, bonded 0-1, 1-2, 1-3, ball 0 fixed; the others thrown so
// that every bond carries normal, shear, twisting and bending load after a few steps.
World small_bonded_world()
{
    World w;
    Material m;
    m.name = "aggregate";
    m.density = 2650.0;
    m.contact_modulus = 1.0e8;
    m.stiffness_ratio = 2.5;
    m.friction = 0.5;
    w.materials.push_back(m);
    const double r = 1.0e-3;
    for (const Vec3& x : {Vec3(0, 0, 0), Vec3(2 * r, 0, 0), Vec3(4 * r, 0, 0), Vec3(2 * r, 2 * r, 0)})
        w.balls.push_back(make_ball(x, r, m.density, 0));
    w.balls[0].fixed = true;
    w.balls[1].velocity = Vec3(0.01, -0.02, 0.005);
    w.balls[2].velocity = Vec3(-0.03, 0.01, 0.02);
    w.balls[2].spin = Vec3(1.0, -2.0, 3.0);
    w.balls[3].spin = Vec3(-0.5, 0.25, 4.0);
    w.balls[3].orientation = Quat(Eigen::AngleAxisd(0.3, Vec3(1, 2, 3).normalized()));
    BondSpec spec;
    spec.modulus = 1.0e8;
    spec.stiffness_ratio = 2.5;
    spec.radius_multiplier = 1.0;
    spec.tensile.value = 1.0e9;   // far above any stress here: nothing breaks
    spec.shear.value = 1.0e9;
    bond_pairs(w, spec, {{0, 1}, {1, 2}, {1, 3}});
    w.settings.dt_safety = 0.2;   // dt = 0.2 x the estimate
    prepare(w);
    return w;
}

void advance_steps(World& w, int n)
{
    for (int k = 0; k < n; ++k) advance(w);
}

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

// Doubles that stress text and binary storage: round-off prone decimals, signed
// zero, subnormals, extremes, and 200 random bit patterns (finite ones kept).
std::vector<double> awkward_doubles()
{
    std::vector<double> v = {0.1, 1.0 / 3.0, 0.1 + 0.2, -0.0, 0.0, std::numbers::pi,
                             std::numeric_limits<double>::denorm_min(),
                             std::numeric_limits<double>::min(), std::numeric_limits<double>::max(),
                             -std::numeric_limits<double>::max(), 1.0e-300, -123456789.123456789,
                             std::numeric_limits<double>::epsilon()};
    std::mt19937_64 gen(20140101);
    while (v.size() < 213) {
        const double x = std::bit_cast<double>(gen());
        if (std::isfinite(x)) v.push_back(x);
    }
    return v;
}

// ---------------------------------------------------------------- raw HDF5 reading

struct Handle {   // closes with the function that matches how it was opened
    hid_t id;
    herr_t (*close)(hid_t);
    ~Handle()
    {
        if (id >= 0) close(id);
    }
};

template <class T>
struct Read {
    std::vector<T> values;
    std::vector<hsize_t> dims;
};

// Reads a whole dataset, after checking its stored type is exactly `file_type`.
template <class T>
Read<T> read_dataset(hid_t file, const std::string& path, hid_t file_type, hid_t memory_type)
{
    Handle set{H5Dopen2(file, path.c_str(), H5P_DEFAULT), H5Dclose};
    if (set.id < 0) throw std::runtime_error("no dataset " + path);
    Handle type{H5Dget_type(set.id), H5Tclose};
    if (H5Tequal(type.id, file_type) <= 0) throw std::runtime_error("unexpected stored type of " + path);
    Handle space{H5Dget_space(set.id), H5Sclose};
    Read<T> r;
    r.dims.resize(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space.id)));
    H5Sget_simple_extent_dims(space.id, r.dims.data(), nullptr);
    r.values.resize(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space.id)));
    if (!r.values.empty() && H5Dread(set.id, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, r.values.data()) < 0)
        throw std::runtime_error("H5Dread " + path);
    return r;
}

Read<double> read_doubles(hid_t f, const std::string& p) { return read_dataset<double>(f, p, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE); }
Read<std::int32_t> read_i32(hid_t f, const std::string& p) { return read_dataset<std::int32_t>(f, p, H5T_STD_I32LE, H5T_NATIVE_INT32); }

// A string attribute, variable- or fixed-length.
std::string read_string_attribute(hid_t file, const std::string& object, const std::string& name)
{
    Handle attr{H5Aopen_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
    if (attr.id < 0) throw std::runtime_error("no attribute " + object + "@" + name);
    Handle type{H5Aget_type(attr.id), H5Tclose};
    if (H5Tget_class(type.id) != H5T_STRING) throw std::runtime_error(object + "@" + name + " is not a string");
    if (H5Tis_variable_str(type.id) > 0) {
        char* text = nullptr;   // read in the stored character set (HDF5 does not convert ASCII <-> UTF-8)
        if (H5Aread(attr.id, type.id, &text) < 0) throw std::runtime_error("H5Aread " + name);
        std::string s = text ? text : "";
        H5free_memory(text);
        return s;
    }
    std::string s(H5Tget_size(type.id), '\0');
    H5Aread(attr.id, type.id, s.data());
    return s.substr(0, s.find('\0'));
}

template <class T>
T read_scalar_attribute(hid_t file, const std::string& object, const std::string& name, hid_t file_type,
                        hid_t memory_type)
{
    Handle attr{H5Aopen_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
    if (attr.id < 0) throw std::runtime_error("no attribute " + object + "@" + name);
    Handle type{H5Aget_type(attr.id), H5Tclose};
    if (H5Tequal(type.id, file_type) <= 0) throw std::runtime_error("unexpected type of " + object + "@" + name);
    T value{};
    H5Aread(attr.id, memory_type, &value);
    return value;
}

// Every component of a list of 3-vectors, row-major, compared bit for bit.
void expect_vec3s(const Read<double>& r, const std::vector<Vec3>& v, const std::string& what)
{
    ASSERT_EQ(r.dims, (std::vector<hsize_t>{v.size(), 3})) << what;
    for (std::size_t i = 0; i < v.size(); ++i)
        for (int c = 0; c < 3; ++c) EXPECT_TRUE(same_bits(r.values[3 * i + c], v[i][c])) << what << " " << i << "," << c;
}

void expect_doubles(const Read<double>& r, const std::vector<double>& v, const std::string& what)
{
    ASSERT_EQ(r.dims, (std::vector<hsize_t>{v.size()})) << what;
    for (std::size_t i = 0; i < v.size(); ++i) EXPECT_TRUE(same_bits(r.values[i], v[i])) << what << " " << i;
}

std::map<std::string, std::string> some_provenance()
{
    return {{"seed", "42"}, {"scene_path", "cases/tiny.toml"}, {"build", "test build"}};
}

// ---------------------------------------------------------------- snapshot_of

TEST(OutputSnapshot, CopiesTheWorldAndTheRimStressesOfEachBond)
{
    World w = small_bonded_world();
    advance_steps(w, 25);
    const Snapshot s = snapshot_of(w);
    EXPECT_EQ(s.step, w.step);
    EXPECT_TRUE(same_bits(s.time, w.time));
    ASSERT_EQ(s.position.size(), 4u);
    for (std::size_t i = 0; i < 4; ++i) {
        const Ball& b = w.balls[i];
        EXPECT_EQ(s.position[i], b.position);
        const auto id = static_cast<BallId>(i);   // synchronous v^n, at the time of the positions
        EXPECT_EQ(s.velocity[i], synchronous_velocity(w, id));
        EXPECT_EQ(s.spin[i], synchronous_spin(w, id));
        EXPECT_EQ(s.orientation[i].coeffs(), b.orientation.coeffs());
        EXPECT_EQ(s.radius[i], b.radius);
        EXPECT_EQ(s.fixed[i], b.fixed ? 1 : 0);
        EXPECT_EQ(s.force[i], w.force[i]);       // contact loads of the last step
    }
    EXPECT_GT(w.force[0].norm(), 0.0);           // the clamp carries load: the test sees real data
    ASSERT_EQ(s.bond_pair.size(), 3u);
    for (std::size_t k = 0; k < 3; ++k) {
        const auto& bond = w.bonds[k];
        const auto& p = bond.params;
        const auto& st = bond.state;
        EXPECT_EQ(s.bond_pair[k], std::make_pair(bond.a, bond.b));
        EXPECT_EQ(s.bond_force_n[k], st.force_n);
        EXPECT_EQ(s.bond_force_s[k], st.force_s);
        EXPECT_EQ(s.bond_moment_n[k], st.moment_n);
        EXPECT_EQ(s.bond_moment_s[k], st.moment_s);
        // seed Eqs. 6-7 with A = pi R^2, I = pi R^4/4, J = pi R^4/2 from the bond radius
        // (theory.md §2.1), evaluated here independently of the law's members.
        const double rb = p.radius;
        const double area = std::numbers::pi * rb * rb;
        const double sigma = -st.force_n / area + st.moment_s.norm() * rb / (area * rb * rb / 4.0);
        const double tau = st.force_s.norm() / area + std::abs(st.moment_n) * rb / (area * rb * rb / 2.0);
        EXPECT_NE(st.force_n, 0.0);
        EXPECT_GT(st.force_s.norm() * st.moment_s.norm() * std::abs(st.moment_n), 0.0);
        // a few roundings apart (different operation order): 1e-13 relative of the larger term
        const double scale_s = std::abs(st.force_n / area) + st.moment_s.norm() * rb / (area * rb * rb / 4.0);
        const double scale_t = st.force_s.norm() / area + std::abs(st.moment_n) * rb / (area * rb * rb / 2.0);
        EXPECT_NEAR(s.bond_sigma_max[k], sigma, 1e-13 * scale_s);
        EXPECT_NEAR(s.bond_tau_max[k], tau, 1e-13 * scale_t);
    }
}

TEST(OutputSnapshot, WorldBeforePrepareHasZeroForces)
{
    World w;
    w.balls.push_back(make_ball(Vec3(1, 2, 3), 0.5, 1000.0, 0));
    const Snapshot s = snapshot_of(w);   // w.force is still empty: no loads yet
    ASSERT_EQ(s.force.size(), 1u);
    EXPECT_EQ(s.force[0], Vec3::Zero());
}

// A cube of eight overlapping balls (1 % of the radius), shaken and held together by inward
// loads, with a platen below and a mould around, neither touched.
World contact_world(BallBallLaw law, bool bonded = false)
{
    World w;
    w.materials.push_back({"stone", 2650.0, 1.0e8, 2.0, 0.5});
    const double r = 1.0e-3, d = 1.98e-3;
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-0.05, 0.05);
    for (int i = 0; i < 8; ++i) {
        w.balls.push_back(make_ball(Vec3((i & 1) * d, ((i >> 1) & 1) * d, ((i >> 2) & 1) * d), r, 2650.0, 0));
        w.balls.back().velocity = Vec3(u(rng), u(rng), u(rng));
        w.balls.back().spin = Vec3(u(rng), u(rng), u(rng)) * 100.0;
    }
    w.ball_ball_law = law;
    if (law == BallBallLaw::burgers)
        w.burgers_contact = {test::burgers_from_times(2.0e5, 1.0e-3, 2.0e-4, 0.5).params(), 2.0};
    Wall platen;
    platen.name = "bottom_platen";
    platen.point = Vec3(0, 0, -1.5 * r);   // half a radius below the lowest balls, moving away
    platen.direction = Vec3(0, 0, 1);
    platen.velocity = Vec3(0, 0, -1.0e-3);
    Wall mould;
    mould.name = "mould";
    mould.kind = Wall::Kind::cylinder;
    mould.point = Vec3(0.5 * d, 0.5 * d, 0);
    mould.direction = Vec3(0, 0, 1);
    mould.radius = 3.0e-3;
    w.walls = {platen, mould};
    const Vec3 centre(0.5 * d, 0.5 * d, 0.5 * d);
    for (Ball& b : w.balls) b.applied_force = -2.0 * (b.position - centre).normalized();   // holds it together [N]
    w.settings.skin = 1.0e-3;   // the face diagonals (gap 0.8 mm) are candidates that do not touch
    if (bonded) {
        BondSpec spec;
        spec.modulus = 1.0e8;
        spec.stiffness_ratio = 2.5;
        spec.radius_multiplier = 1.0;
        spec.tensile.value = 1.0e9;   // nothing breaks
        spec.shear.value = 1.0e9;
        bond_pairs(w, spec, {{0, 1}, {2, 3}});
    }
    w.settings.dt_safety = 0.2;
    prepare(w);
    return w;
}

// The force network balances each ball (Newton's third law, stage 4 of theory.md §7.1): the
// contact forces of the snapshot, F = -F_n n + F_s on a and -F on b, sum to each ball's
// contact force when nothing else acts on it (no bonds, and the balls stay off the walls,
// which the test checks).
TEST(OutputSnapshot, ContactForceNetworkBalancesEveryBallBothLaws)
{
    for (const BallBallLaw law : {BallBallLaw::linear, BallBallLaw::burgers}) {
        World w = contact_world(law);
        std::size_t touched = 0, parted = 0;
        for (int k = 0; k < 30; ++k) {
            advance_steps(w, 5);
            for (const Wall& x : w.walls) ASSERT_EQ(x.force, Vec3::Zero()) << "a ball touched " << x.name;
            const Snapshot s = snapshot_of(w);
            std::vector<Vec3> sum(w.balls.size(), Vec3::Zero());
            for (std::size_t c = 0; c < s.contact_pair.size(); ++c) {
                const auto [a, b] = s.contact_pair[c];
                const Vec3 n = (s.position[b] - s.position[a]).normalized();
                EXPECT_LT(std::abs(s.contact_force_s[c].dot(n)), 1e-9 * s.contact_force_s[c].norm() + 1e-300)
                    << "shear force out of the contact plane";
                const Vec3 f = -s.contact_force_n[c] * n + s.contact_force_s[c];
                sum[a] += f;
                sum[b] -= f;
            }
            touched += s.contact_pair.size();
            parted += w.contact_candidates() - s.contact_pair.size();
            double scale = 0.0;   // the largest contact force: the rounding of the sums is relative to it
            for (double f : s.contact_force_n) scale = std::max(scale, std::abs(f));
            for (std::size_t i = 0; i < w.balls.size(); ++i)
                EXPECT_LE((sum[i] - s.force[i]).norm(), 1e-12 * scale) << "ball " << i << ", step " << s.step;
        }
        EXPECT_GT(touched, 150u);   // the network is not empty (of 12 cube edges x 30 snapshots, ~200 touch) ...
        EXPECT_GT(parted, 300u);    // ... and the candidates that do not touch are left out
    }
}

// The drawn walls: a platen's rectangle lies in its plane, covers every ball's shadow and
// faces the balls; a mould's tube lies at its radius, spans the balls' height and faces its axis.
TEST(OutputSnapshot, WallSurfacesLieOnTheWallsCoverTheBallsAndFaceThem)
{
    World w = contact_world(BallBallLaw::linear);
    advance_steps(w, 10);
    const Snapshot s = snapshot_of(w);
    ASSERT_EQ(s.wall_name, (std::vector<std::string>{"bottom_platen", "mould"}));
    EXPECT_EQ(s.wall_kind, (std::vector<int>{0, 1}));
    EXPECT_EQ(s.wall_point[0], w.walls[0].point);
    EXPECT_EQ(s.wall_velocity[0], w.walls[0].velocity);
    EXPECT_EQ(s.wall_radius, (std::vector<double>{0.0, 3.0e-3}));
    ASSERT_EQ(s.wall_quad.size(), 1u + 48u);
    const double r = 1.0e-3;
    for (std::size_t q = 0; q < s.wall_quad.size(); ++q) {
        const Wall& x = w.walls[static_cast<std::size_t>(s.quad_wall[q])];
        const auto& v = s.wall_quad[q];
        const Vec3 facing = (s.wall_vertex[v[1]] - s.wall_vertex[v[0]]).cross(s.wall_vertex[v[2]] - s.wall_vertex[v[1]]);
        Vec3 centre = Vec3::Zero();
        for (int i : v) centre += 0.25 * s.wall_vertex[i];
        if (x.kind == Wall::Kind::plane) {
            for (int i : v) EXPECT_NEAR((s.wall_vertex[i] - x.point).dot(x.direction), 0.0, 1e-15);
            EXPECT_GT(facing.normalized().dot(x.direction), 1.0 - 1e-12);   // towards the balls
            for (const Vec3& c : s.position) {   // every ball's shadow inside the rectangle, with its radius
                const Vec3 e1 = s.wall_vertex[v[1]] - s.wall_vertex[v[0]], e2 = s.wall_vertex[v[3]] - s.wall_vertex[v[0]];
                const double a = (c - s.wall_vertex[v[0]]).dot(e1) / e1.norm();
                const double b = (c - s.wall_vertex[v[0]]).dot(e2) / e2.norm();
                EXPECT_GE(a, r);
                EXPECT_LE(a, e1.norm() - r);
                EXPECT_GE(b, r);
                EXPECT_LE(b, e2.norm() - r);
            }
        } else {
            for (int i : v) {
                const Vec3 rel = s.wall_vertex[i] - x.point;
                EXPECT_NEAR((rel - rel.dot(x.direction) * x.direction).norm(), x.radius, 1e-15);
                for (const Vec3& c : s.position) {   // spans the balls' height
                    if (i == v[0]) {
                        EXPECT_LE(rel.dot(x.direction), (c - x.point).dot(x.direction) - r);
                    }
                    if (i == v[1]) {
                        EXPECT_GE(rel.dot(x.direction), (c - x.point).dot(x.direction) + r);
                    }
                }
            }
            Vec3 inward = x.point - centre;
            inward -= inward.dot(x.direction) * x.direction;
            EXPECT_GT(facing.normalized().dot(inward.normalized()), 0.99);   // towards the axis (48 facets)
        }
    }
}

// ---------------------------------------------------------------- HDF5

TEST(OutputHdf5, SnapshotsRoundTripBitwise)
{
    OutputDir dir;
    World w = small_bonded_world();
    std::vector<Snapshot> taken;
    {
        ResultWriter writer(dir.path(), "run", "[scene]\n", some_provenance());
        taken.push_back(snapshot_of(w));
        writer.add_snapshot(taken.back());
        advance_steps(w, 30);
        taken.push_back(snapshot_of(w));
        writer.add_snapshot(taken.back());
        writer.finish({}, {});
    }
    Handle f{H5Fopen((dir.path() / "run.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
    ASSERT_GE(f.id, 0);
    for (const Snapshot& s : taken) {
        const std::string g = "/snapshots/" + std::to_string(s.step);
        EXPECT_EQ(read_scalar_attribute<std::int64_t>(f.id, g, "step", H5T_STD_I64LE, H5T_NATIVE_INT64), s.step);
        EXPECT_TRUE(same_bits(read_scalar_attribute<double>(f.id, g, "time", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE), s.time));
        expect_vec3s(read_doubles(f.id, g + "/balls/position"), s.position, "position");
        expect_vec3s(read_doubles(f.id, g + "/balls/velocity"), s.velocity, "velocity");
        expect_vec3s(read_doubles(f.id, g + "/balls/spin"), s.spin, "spin");
        expect_vec3s(read_doubles(f.id, g + "/balls/force"), s.force, "force");
        expect_doubles(read_doubles(f.id, g + "/balls/radius"), s.radius, "radius");
        const Read<double> q = read_doubles(f.id, g + "/balls/orientation");
        ASSERT_EQ(q.dims, (std::vector<hsize_t>{4, 4}));
        for (std::size_t i = 0; i < 4; ++i) {   // w x y z
            EXPECT_TRUE(same_bits(q.values[4 * i + 0], s.orientation[i].w()));
            EXPECT_TRUE(same_bits(q.values[4 * i + 1], s.orientation[i].x()));
            EXPECT_TRUE(same_bits(q.values[4 * i + 2], s.orientation[i].y()));
            EXPECT_TRUE(same_bits(q.values[4 * i + 3], s.orientation[i].z()));
        }
        EXPECT_EQ(read_i32(f.id, g + "/balls/fixed").values, (std::vector<std::int32_t>{1, 0, 0, 0}));
        EXPECT_EQ(read_i32(f.id, g + "/balls/id").values, (std::vector<std::int32_t>{0, 1, 2, 3}));
        const Read<std::int32_t> pair = read_i32(f.id, g + "/bonds/pair");
        EXPECT_EQ(pair.dims, (std::vector<hsize_t>{3, 2}));
        EXPECT_EQ(pair.values, (std::vector<std::int32_t>{0, 1, 1, 2, 1, 3}));
        expect_doubles(read_doubles(f.id, g + "/bonds/force_n"), s.bond_force_n, "force_n");
        expect_vec3s(read_doubles(f.id, g + "/bonds/force_s"), s.bond_force_s, "force_s");
        expect_doubles(read_doubles(f.id, g + "/bonds/moment_n"), s.bond_moment_n, "moment_n");
        expect_vec3s(read_doubles(f.id, g + "/bonds/moment_s"), s.bond_moment_s, "moment_s");
        expect_doubles(read_doubles(f.id, g + "/bonds/sigma_max"), s.bond_sigma_max, "sigma_max");
        expect_doubles(read_doubles(f.id, g + "/bonds/tau_max"), s.bond_tau_max, "tau_max");
        for (const auto& [set, unit] : std::map<std::string, std::string>{
                 {"balls/position", "m"}, {"balls/velocity", "m/s"}, {"balls/spin", "rad/s"},
                 {"balls/force", "N"}, {"balls/radius", "m"}, {"bonds/force_n", "N"},
                 {"bonds/moment_s", "N m"}, {"bonds/sigma_max", "Pa"}, {"bonds/tau_max", "Pa"}})
            EXPECT_EQ(read_string_attribute(f.id, g + "/" + set, "units"), unit) << set;
    }
    EXPECT_NE(taken[0].position[2], taken[1].position[2]);   // the two snapshots differ
}

TEST(OutputHdf5, HistoryAndBreakagesRoundTripBitwise)
{
    OutputDir dir;
    const std::vector<double> x = awkward_doubles();
    History h;
    h.columns = {{"time", "s"}, {"wall.top.force_z", "N"}, {"bond.0-1.sigma_max", "Pa"}, {"step", "-"}};
    for (std::size_t r = 0; r < x.size(); ++r)
        h.rows.push_back({x[r], x[(r + 1) % x.size()], -x[r], static_cast<double>(r)});
    std::vector<Breakage> br = {
        {12, 1.5e-6, 0, 1, Vec3(1e-3, -2e-3, 0.1), BreakMode::tension, 2.5e6, 1.0e5},
        {40, 4.25e-6, 2, 7, Vec3(-0.0, 1.0 / 3.0, 5e-324), BreakMode::both, 3.0e6, 7.5e6},
        {41, 4.5e-6, 3, 4, Vec3(0.5, 0.25, 0.125), BreakMode::shear, -1.0e5, 8.0e6}};
    {
        ResultWriter writer(dir.path(), "run", "", {});
        writer.finish(h, br);
    }
    Handle f{H5Fopen((dir.path() / "run.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
    ASSERT_GE(f.id, 0);
    for (std::size_t j = 0; j < h.columns.size(); ++j) {
        std::vector<double> column;
        for (const auto& row : h.rows) column.push_back(row[j]);
        const std::string p = "/history/" + h.columns[j].name;
        expect_doubles(read_doubles(f.id, p), column, p);
        EXPECT_EQ(read_string_attribute(f.id, p, "units"), h.columns[j].unit);
    }
    const auto steps = read_dataset<std::int64_t>(f.id, "/breakages/step", H5T_STD_I64LE, H5T_NATIVE_INT64);
    EXPECT_EQ(steps.values, (std::vector<std::int64_t>{12, 40, 41}));
    expect_doubles(read_doubles(f.id, "/breakages/time"), {1.5e-6, 4.25e-6, 4.5e-6}, "time");
    EXPECT_EQ(read_i32(f.id, "/breakages/a").values, (std::vector<std::int32_t>{0, 2, 3}));
    EXPECT_EQ(read_i32(f.id, "/breakages/b").values, (std::vector<std::int32_t>{1, 7, 4}));
    expect_vec3s(read_doubles(f.id, "/breakages/point"), {br[0].point, br[1].point, br[2].point}, "point");
    const auto mode = read_dataset<std::uint8_t>(f.id, "/breakages/mode", H5T_STD_U8LE, H5T_NATIVE_UINT8);
    EXPECT_EQ(mode.values, (std::vector<std::uint8_t>{1, 3, 2}));   // theory.md §2.3 codes
    expect_doubles(read_doubles(f.id, "/breakages/sigma_max"), {2.5e6, 3.0e6, -1.0e5}, "sigma_max");
    expect_doubles(read_doubles(f.id, "/breakages/tau_max"), {1.0e5, 7.5e6, 8.0e6}, "tau_max");
}

TEST(OutputHdf5, EmptyHistoryAndNoBreakagesGiveEmptyDatasets)
{
    OutputDir dir;
    History h;
    h.columns = {{"time", "s"}};
    {
        ResultWriter writer(dir.path(), "run", "", {});
        writer.finish(h, {});
    }
    Handle f{H5Fopen((dir.path() / "run.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
    EXPECT_EQ(read_doubles(f.id, "/history/time").dims, (std::vector<hsize_t>{0}));
    EXPECT_EQ(read_doubles(f.id, "/breakages/point").dims, (std::vector<hsize_t>{0, 3}));
}

TEST(OutputHdf5, SceneTextAndProvenanceAreStringAttributes)
{
    OutputDir dir;
    std::string scene = "# caf\xc3\xa9 \"quoted\" \\ back-slash\n[bonds]\nmodulus = 1e8\n";
    while (scene.size() < 100000) scene += "# padding past the 64 KiB compact attribute limit\n";
    {
        ResultWriter writer(dir.path(), "run", scene, some_provenance());
        writer.finish({}, {});
    }
    Handle f{H5Fopen((dir.path() / "run.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
    EXPECT_EQ(read_string_attribute(f.id, "/", "scene"), scene);
    EXPECT_EQ(read_string_attribute(f.id, "/provenance", "seed"), "42");
    EXPECT_EQ(read_string_attribute(f.id, "/provenance", "scene_path"), "cases/tiny.toml");
    EXPECT_EQ(read_string_attribute(f.id, "/provenance", "build"), "test build");   // caller's value wins
    EXPECT_EQ(read_string_attribute(f.id, "/provenance", "version"), ADEM_VERSION);   // filled in
    const std::string created = read_string_attribute(f.id, "/provenance", "created");
    EXPECT_EQ(created.size(), 20u) << created;   // YYYY-MM-DDTHH:MM:SSZ
    EXPECT_EQ(created.back(), 'Z');
}

TEST(OutputHdf5, LibraryFailureNamesTheCallAndThePath)
{
    OutputDir dir;
    const fs::path blocker = partial_path(dir.path() / "run.h5");   // a non-empty directory where the file goes
    fs::create_directories(blocker / "x");
    try {
        ResultWriter writer(dir.path(), "run", "", {});
        FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("H5Fcreate"), std::string::npos) << what;
        EXPECT_NE(what.find(blocker.string()), std::string::npos) << what;
    }
}

TEST(OutputHdf5, MalformedSnapshotIsRefused)
{
    OutputDir dir;
    ResultWriter writer(dir.path(), "run", "", {});
    World w = small_bonded_world();
    Snapshot s = snapshot_of(w);
    writer.add_snapshot(s);
    EXPECT_THROW(writer.add_snapshot(s), InvariantError);   // step 0 again
    s.step = 1;
    s.bond_pair[1].second = 4;   // only balls 0..3 exist
    EXPECT_THROW(writer.add_snapshot(s), InvariantError);
    s = snapshot_of(w);
    s.step = 2;
    s.radius.pop_back();
    EXPECT_THROW(writer.add_snapshot(s), InvariantError);
}

// ---------------------------------------------------------------- CSV

std::vector<std::string> split(const std::string& line)
{
    std::vector<std::string> out;
    std::stringstream in(line);
    std::string field;
    while (std::getline(in, field, ',')) out.push_back(field);
    return out;
}

TEST(OutputCsv, ParsesBackToTheSameDoubles)
{
    OutputDir dir;
    const std::vector<double> x = awkward_doubles();
    History h;
    h.columns = {{"time", "s"}, {"wall.top.force_z", "N"}, {"ball.3.moment_x", "N m"}};
    for (std::size_t r = 0; r < x.size(); ++r) h.rows.push_back({x[r], -x[r], x[x.size() - 1 - r]});
    {
        ResultWriter writer(dir.path(), "run", "", {});
        writer.finish(h, {});
    }
    std::ifstream in(dir.path() / "run.csv");
    std::string line;
    ASSERT_TRUE(std::getline(in, line));
    EXPECT_EQ(split(line), (std::vector<std::string>{"time [s]", "wall.top.force_z [N]", "ball.3.moment_x [N m]"}));
    std::size_t r = 0;
    while (std::getline(in, line)) {
        const auto fields = split(line);
        ASSERT_LT(r, h.rows.size());
        ASSERT_EQ(fields.size(), 3u) << line;
        for (std::size_t j = 0; j < 3; ++j) {
            char* end = nullptr;
            const double v = std::strtod(fields[j].c_str(), &end);
            EXPECT_EQ(*end, '\0') << fields[j];
            EXPECT_TRUE(same_bits(v, h.rows[r][j])) << fields[j];   // 17 digits identify a binary64
        }
        ++r;
    }
    EXPECT_EQ(r, h.rows.size());
}

TEST(OutputCsv, RowOfWrongWidthIsRefused)
{
    OutputDir dir;
    History h;
    h.columns = {{"time", "s"}, {"step", "-"}};
    h.rows = {{0.0, 0.0}, {1.0}};
    ResultWriter writer(dir.path(), "run", "", {});
    EXPECT_THROW(writer.finish(h, {}), InvariantError);
    h.rows = {};
    h.columns = {{"a,b", "-"}};   // a comma would split the CSV header
    EXPECT_THROW(writer.finish(h, {}), InvariantError);
}

// ---------------------------------------------------------------- XDMF

namespace pt = boost::property_tree;

std::string attr(const pt::ptree& node, const std::string& name)
{
    return node.get<std::string>("<xmlattr>." + name);
}

std::vector<std::size_t> numbers_of(const std::string& text)
{
    std::vector<std::size_t> out;
    std::stringstream in(text);
    std::size_t v;
    while (in >> v) out.push_back(v);
    return out;
}

std::string trimmed(std::string s)
{
    const auto a = s.find_first_not_of(" \t\r\n");
    const auto b = s.find_last_not_of(" \t\r\n");
    return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

// One DataItem: opens the dataset it names and checks Dimensions, NumberType and
// Precision against what HDF5 holds (XDMF 3: Format="HDF", "file:/path").
// Returns the dataset's dims.
std::vector<hsize_t> check_data_item(const pt::ptree& item, const fs::path& xdmf_dir, std::set<std::string>& seen)
{
    EXPECT_EQ(attr(item, "Format"), "HDF");
    const std::string ref = trimmed(item.data());
    const auto colon = ref.find(':');
    EXPECT_NE(colon, std::string::npos) << ref;
    const fs::path file = xdmf_dir / ref.substr(0, colon);
    const std::string path = ref.substr(colon + 1);
    Handle f{H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
    EXPECT_GE(f.id, 0) << file;
    Handle set{H5Dopen2(f.id, path.c_str(), H5P_DEFAULT), H5Dclose};
    EXPECT_GE(set.id, 0) << ref;
    if (set.id < 0) return {};
    seen.insert(path);
    Handle space{H5Dget_space(set.id), H5Sclose};
    std::vector<hsize_t> dims(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space.id)));
    H5Sget_simple_extent_dims(space.id, dims.data(), nullptr);
    const std::vector<std::size_t> declared = numbers_of(attr(item, "Dimensions"));
    EXPECT_EQ(std::vector<hsize_t>(declared.begin(), declared.end()), dims) << ref;
    Handle type{H5Dget_type(set.id), H5Tclose};
    const std::size_t size = H5Tget_size(type.id);
    const char* number = H5Tget_class(type.id) == H5T_FLOAT          ? "Float"
                         : size == 1 && H5Tget_sign(type.id) == H5T_SGN_NONE ? "UChar"
                                                                           : "Int";
    EXPECT_EQ(attr(item, "NumberType"), number) << ref;
    EXPECT_EQ(attr(item, "Precision"), std::to_string(size)) << ref;
    return dims;
}

// What each grid of a snapshot must be: its topology, points, cells and attributes.
struct GridShape {
    std::string topology;
    std::size_t per = 0, elements = 0, points = 0;
    std::string center;
    std::set<std::string> attributes;
};

std::map<std::string, GridShape> expected_grids(const Snapshot& s)
{
    std::map<std::string, GridShape> out;
    const std::size_t n = s.position.size();
    out["balls"] = {"Polyvertex", 1, n, n, "Node", {"radius", "velocity", "spin", "force", "fixed", "id"}};
    if (!s.bond_pair.empty())
        out["bonds"] = {"Polyline", 2, s.bond_pair.size(), n, "Cell",
                        {"force_n", "force_s", "moment_n", "moment_s", "sigma_max", "tau_max"}};
    if (!s.contact_pair.empty())
        out["contacts"] = {"Polyline", 2, s.contact_pair.size(), n, "Cell", {"force_n", "force_s"}};
    if (!s.wall_quad.empty())
        out["walls"] = {"Quadrilateral", 4, s.wall_quad.size(), s.wall_vertex.size(), "Cell", {"wall", "force", "velocity"}};
    if (!s.broken.empty())
        out["broken"] = {"Polyvertex", 1, s.broken.size(), s.broken.size(), "Node",
                         {"mode", "step", "time", "sigma_max", "tau_max"}};
    return out;
}

TEST(OutputXdmf, WellFormedAndEveryDataItemIsADatasetOfTheH5)
{
    OutputDir dir;
    World w = contact_world(BallBallLaw::linear, /*bonded=*/true);
    std::vector<Snapshot> taken;
    std::vector<Breakage> log(3);   // a breakage log of three, the snapshots seeing 0, 1, 3 and 3 of it
    for (std::size_t k = 0; k < log.size(); ++k) {
        log[k].step = static_cast<std::int64_t>(k);
        log[k].point = Vec3(1e-3 * k, 0, 0);
        log[k].mode = BreakMode::tension;
    }
    const std::size_t seen_breaks[] = {0, 1, 3, 3};
    {
        ResultWriter writer(dir.path() / "out", "run", "", {});
        for (int k = 0; k < 3; ++k) {
            taken.push_back(snapshot_of(w));
            taken.back().broken.assign(log.begin(), log.begin() + static_cast<std::ptrdiff_t>(seen_breaks[k]));
            writer.add_snapshot(taken.back());
            advance_steps(w, 7);
        }
        Snapshot bare = snapshot_of(w);   // every bond, contact and wall gone: only balls and the broken
        bare.bond_pair.clear();
        bare.bond_force_n.clear(), bare.bond_force_s.clear(), bare.bond_moment_n.clear();
        bare.bond_moment_s.clear(), bare.bond_sigma_max.clear(), bare.bond_tau_max.clear();
        bare.contact_pair.clear(), bare.contact_force_n.clear(), bare.contact_force_s.clear();
        bare.wall_vertex.clear(), bare.wall_quad.clear(), bare.quad_wall.clear();
        bare.broken = log;
        taken.push_back(bare);
        writer.add_snapshot(bare);
        writer.finish(log);
    }
    ASSERT_FALSE(taken[0].contact_pair.empty());   // the test sees a real network and real walls
    ASSERT_FALSE(taken[0].wall_quad.empty());
    const fs::path xdmf = dir.path() / "out" / "run.xdmf";
    pt::ptree doc;
    ASSERT_NO_THROW(pt::read_xml(xdmf.string(), doc)) << "not well-formed XML";
    const pt::ptree& root = doc.get_child("Xdmf");
    EXPECT_EQ(attr(root, "Version"), "3.0");
    const pt::ptree& temporal = root.get_child("Domain.Grid");
    EXPECT_EQ(attr(temporal, "GridType"), "Collection");
    EXPECT_EQ(attr(temporal, "CollectionType"), "Temporal");

    std::set<std::string> seen;
    std::size_t k = 0;
    for (const auto& [tag, step] : temporal) {
        if (tag != "Grid") continue;
        ASSERT_LT(k, taken.size());
        const Snapshot& s = taken[k++];
        EXPECT_EQ(attr(step, "CollectionType"), "Spatial");
        char* end = nullptr;
        const std::string tv = attr(step.get_child("Time"), "Value");
        EXPECT_TRUE(same_bits(std::strtod(tv.c_str(), &end), s.time)) << tv;   // 17 digits: exact
        const std::map<std::string, GridShape> expected = expected_grids(s);
        std::set<std::string> names_of_grids;
        for (const auto& [t, g] : step) {
            if (t != "Grid") continue;
            const std::string name = attr(g, "Name");
            names_of_grids.insert(name);
            ASSERT_EQ(expected.count(name), 1u) << "unexpected grid " << name << " at step " << s.step;
            const GridShape& e = expected.at(name);
            const pt::ptree& topo = g.get_child("Topology");
            EXPECT_EQ(attr(topo, "TopologyType"), e.topology) << name;
            EXPECT_EQ(std::stoul(attr(topo, "NodesPerElement")), e.per) << name;
            EXPECT_EQ(std::stoul(attr(topo, "NumberOfElements")), e.elements) << name;
            const auto conn = check_data_item(topo.get_child("DataItem"), xdmf.parent_path(), seen);
            ASSERT_FALSE(conn.empty()) << name;
            EXPECT_EQ(conn[0] * (conn.size() > 1 ? conn[1] : 1), e.elements * e.per) << name;   // cells = size / per
            EXPECT_EQ(attr(g.get_child("Geometry"), "GeometryType"), "XYZ");
            const auto points = check_data_item(g.get_child("Geometry.DataItem"), xdmf.parent_path(), seen);
            EXPECT_EQ(points, (std::vector<hsize_t>{e.points, 3})) << name;
            std::set<std::string> names;
            for (const auto& [ta, a] : g) {
                if (ta != "Attribute") continue;
                names.insert(attr(a, "Name"));
                const auto dims = check_data_item(a.get_child("DataItem"), xdmf.parent_path(), seen);
                ASSERT_FALSE(dims.empty());
                EXPECT_EQ(attr(a, "Center"), e.center) << name;
                EXPECT_EQ(dims[0], e.center == "Node" ? e.points : e.elements) << name << "/" << attr(a, "Name");
                EXPECT_EQ(attr(a, "AttributeType"), dims.size() == 2 && dims[1] == 3 ? "Vector" : "Scalar");
            }
            EXPECT_EQ(names, e.attributes) << name;
        }
        std::set<std::string> wanted;
        for (const auto& [name, e] : expected) wanted.insert(name);
        EXPECT_EQ(names_of_grids, wanted) << "step " << s.step;
    }
    EXPECT_EQ(k, taken.size());
    // distinct datasets per snapshot: 7 of balls (id, position, radius, velocity, spin, force,
    // fixed), 7 of bonds (pair, 4 scalars, 2 vectors), 3 of contacts (pair, force_n, force_s),
    // 5 of walls (vertices, quads, quad_wall, quad_force, quad_velocity) and, once a bond has
    // broken, 7 of broken (id, point, mode, step, time, sigma_max, tau_max); the bare one has
    // balls and broken only.
    EXPECT_EQ(seen.size(), 22u + 29u + 29u + 14u);
}

// ---------------------------------------------------------------- files

std::vector<fs::path> files_in(const fs::path& dir)
{
    std::vector<fs::path> out;
    for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename());
    std::sort(out.begin(), out.end());
    return out;
}

std::string file_text(const fs::path& p)
{
    std::ifstream in(p, std::ios::binary);
    std::stringstream t;
    t << in.rdbuf();
    return t.str();
}

TEST(OutputFiles, OnlyPartialFilesUntilFinishThenOnlyFinalOnes)
{
    OutputDir dir;
    World w = small_bonded_world();
    ResultWriter writer(dir.path(), "run", "", {});
    writer.add_snapshot(snapshot_of(w));
    EXPECT_EQ(files_in(dir.path()), (std::vector<fs::path>{partial_path("run.h5")}));
    writer.finish({}, {});
    EXPECT_EQ(files_in(dir.path()), (std::vector<fs::path>{"run.csv", "run.h5", "run.xdmf"}));
    EXPECT_EQ(writer.h5_path(), dir.path() / "run.h5");
    EXPECT_EQ(writer.csv_path(), dir.path() / "run.csv");
    EXPECT_EQ(writer.xdmf_path(), dir.path() / "run.xdmf");
}

TEST(OutputFiles, UnfinishedWriterLeavesNothingBehind)
{
    OutputDir dir;
    World w = small_bonded_world();
    {   // an earlier complete run with the same stem stays whole until a rerun completes
        ResultWriter old(dir.path(), "run", "old", {});
        old.finish({}, {});
    }
    const std::vector<fs::path> earlier = files_in(dir.path());
    ASSERT_EQ(earlier.size(), 3u);
    const std::string old_h5 = file_text(dir.path() / "run.h5");
    {
        ResultWriter writer(dir.path(), "run", "", {});
        writer.add_snapshot(snapshot_of(w));
        History h;
        h.columns = {{"time", "s"}};
        writer.begin_history(h.columns);
        writer.add_history_row({1.0});
        EXPECT_TRUE(fs::exists(partial_path(dir.path() / "run.h5")));
        EXPECT_TRUE(fs::exists(partial_path(dir.path() / "run.csv")));
    }   // destroyed before finish(), as when a run throws
    EXPECT_EQ(files_in(dir.path()), earlier);
    EXPECT_TRUE(file_text(dir.path() / "run.h5") == old_h5) << "the earlier result was changed";
}

TEST(OutputFiles, FailedFinishLeavesNothingBehind)
{
    OutputDir dir;
    {
        ResultWriter writer(dir.path(), "run", "", {});
        History h;
        h.columns = {{"time", "s"}};
        h.rows = {{1.0, 2.0}};
        EXPECT_THROW(writer.finish(h, {}), InvariantError);
    }
    EXPECT_TRUE(files_in(dir.path()).empty());
}

TEST(OutputFiles, CreatesAMissingOutputDirectory)
{
    OutputDir dir;
    ResultWriter writer(dir.path() / "a" / "b", "run", "", {});
    writer.finish({}, {});
    EXPECT_TRUE(fs::is_regular_file(dir.path() / "a" / "b" / "run.h5"));
}

TEST(OutputFiles, UnwritableDirectoryGivesAnExceptionNamingThePath)
{
    OutputDir dir;
    const fs::path file = dir.path() / "plain_file";
    std::ofstream(file) << "x";
    try {   // a directory can never be made inside a file
        ResultWriter writer(file / "out", "run", "", {});
        FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find((file / "out").string()), std::string::npos) << e.what();
    }
    EXPECT_EQ(files_in(dir.path()), (std::vector<fs::path>{"plain_file"}));
    if (::geteuid() != 0) {   // root writes anywhere: the permission case needs a normal user
        const fs::path ro = dir.path() / "read_only";
        fs::create_directories(ro);
        fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec);
        try {
            ResultWriter writer(ro, "run", "", {});
            ADD_FAILURE() << "no exception";
        } catch (const std::runtime_error& e) {
            EXPECT_NE(std::string(e.what()).find((ro / "run.h5.partial-").string()), std::string::npos) << e.what();
        }
        fs::permissions(ro, fs::perms::owner_all);
    }
}

// Defence in depth: whatever the scene reader let through, a result never lands outside
// the output directory, and an absolute name never ignores it.
TEST(OutputFiles, NameThatIsNotOneComponentInsideTheDirectoryIsRefused)
{
    OutputDir dir;
    const fs::path out = dir.path() / "out";
    for (const std::string name : {"../escape", "/tmp/absolute", "a/b", "..", ".", ""}) {
        try {
            ResultWriter writer(out, name, "", {});
            ADD_FAILURE() << "accepted \"" << name << "\"";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("output.stem"), std::string::npos) << e.what();
        }
    }
    EXPECT_FALSE(fs::exists(dir.path() / "escape.h5"));
    EXPECT_FALSE(fs::exists(out)) << "nothing is made for a refused name";
}

// A NaN or infinity is never recorded as a result: the writer stops naming the step and item.
TEST(OutputFiles, NonFiniteSnapshotValueNamesTheStepAndTheBond)
{
    OutputDir dir;
    World w = small_bonded_world();
    Snapshot s = snapshot_of(w);
    s.step = 7;
    s.bond_sigma_max[1] = std::numeric_limits<double>::quiet_NaN();
    {
        ResultWriter writer(dir.path(), "run", "", {});
        try {
            writer.add_snapshot(s);
            ADD_FAILURE() << "NaN accepted";
        } catch (const InstabilityError& e) {
            const std::string what = e.what();
            EXPECT_NE(what.find("step 7"), std::string::npos) << what;
            EXPECT_NE(what.find("sigma_max of bond 1-2"), std::string::npos) << what;
        }
    }
    EXPECT_TRUE(files_in(dir.path()).empty());
}

TEST(OutputFiles, NonFiniteHistoryValueNamesTheStepAndTheColumn)
{
    OutputDir dir;
    ResultWriter writer(dir.path(), "run", "", {});
    writer.begin_history({{"time", "s"}, {"step", "-"}, {"bond.0-1.sigma_max", "Pa"}});
    writer.add_history_row({0.0, 0.0, 1.0});
    try {
        writer.add_history_row({1e-6, 10.0, std::numeric_limits<double>::infinity()});
        FAIL() << "infinity accepted";
    } catch (const InstabilityError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("step 10"), std::string::npos) << what;
        EXPECT_NE(what.find("infinity in history column bond.0-1.sigma_max"), std::string::npos) << what;
    }
}

// The history streamed row by row gives the same files as the whole history at once, and
// NAME.h5 names the CSV written with it by checksum and carries a run id.
TEST(OutputFiles, StreamedHistoryEqualsTheWholeAndTheH5NamesItsCsv)
{
    OutputDir dir;
    History h;
    h.columns = {{"time", "s"}, {"x", "m"}};
    for (int i = 0; i < 10000; ++i) h.rows.push_back({1e-6 * i, std::sin(0.01 * i)});   // > one 4096-row block
    {
        ResultWriter whole(dir.path() / "a", "run", "", {});
        whole.finish(h, {});
        ResultWriter streamed(dir.path() / "b", "run", "", {});
        streamed.begin_history(h.columns);
        for (const auto& row : h.rows) streamed.add_history_row(row);
        streamed.finish({});
    }
    const std::string csv = file_text(dir.path() / "a" / "run.csv");
    EXPECT_TRUE(csv == file_text(dir.path() / "b" / "run.csv"));
    h5::Id file = h5::open_file_read_only(dir.path() / "b" / "run.h5");
    EXPECT_EQ(h5::read_dataset<double>(file.get(), "history/x"), h.values("x"));
    h5::Id prov = h5::open_group(file.get(), "provenance");
    Fnv1a64 sum;
    sum.add(csv.data(), csv.size());
    EXPECT_EQ(h5::read_string_attribute(prov.get(), "csv_checksum"), "fnv1a64:" + sum.hex());
    EXPECT_FALSE(h5::read_string_attribute(prov.get(), "run_id").empty());
    EXPECT_EQ(files_in(dir.path() / "b"), (std::vector<fs::path>{"run.csv", "run.h5", "run.xdmf"}));
}

}  // namespace
}  // namespace adem
