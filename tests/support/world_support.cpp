#include "support/world_support.hpp"

#include <Eigen/Eigenvalues>

#include "specimen/lattice.hpp"

#include <cmath>

namespace adem::test {

Material material(double density, double contact_modulus, double stiffness_ratio, double friction)
{
    Material m;
    m.name = "test";
    m.density = density;
    m.contact_modulus = contact_modulus;
    m.stiffness_ratio = stiffness_ratio;
    m.friction = friction;
    return m;
}

World world_from_positions(const std::vector<Vec3>& centres, const std::vector<double>& radii,
                           const Material& mat)
{
    World w;
    w.materials.push_back(mat);
    for (std::size_t i = 0; i < centres.size(); ++i)
        w.balls.push_back(make_ball(centres[i], radii[i], mat.density, 0));
    return w;
}

World world_from_positions(const std::vector<Vec3>& centres, double radius, const Material& mat)
{
    return world_from_positions(centres, std::vector<double>(centres.size(), radius), mat);
}

BondSpec bond_spec(double modulus, double stiffness_ratio, double lambda, double sigma_c, double tau_c)
{
    BondSpec s;
    s.modulus = modulus;
    s.stiffness_ratio = stiffness_ratio;
    s.radius_multiplier = lambda;
    s.tensile.kind = StrengthDistribution::Kind::constant;
    s.tensile.value = sigma_c;
    s.shear.kind = StrengthDistribution::Kind::constant;
    s.shear.value = tau_c;
    return s;
}

Wall plane(const Vec3& point, const Vec3& normal, double friction, double k_n, double k_s)
{
    Wall w;
    w.name = "plane";
    w.kind = Wall::Kind::plane;
    w.point = point;
    w.direction = normal.normalized();
    w.friction = friction;
    w.k_n = k_n;
    w.k_s = k_s;
    return w;
}

Wall cylinder(const Vec3& point, const Vec3& axis, double radius, double friction, double k_n, double k_s)
{
    Wall w;
    w.name = "cylinder";
    w.kind = Wall::Kind::cylinder;
    w.point = point;
    w.direction = axis.normalized();
    w.radius = radius;
    w.friction = friction;
    w.k_n = k_n;
    w.k_s = k_s;
    return w;
}

World bonded_chain(int n, double r, const Material& mat, const BondSpec& spec)
{
    World w = world_from_positions(chain_positions(n, r, Vec3::Zero()), r, mat);
    w.balls[0].fixed = true;
    std::vector<std::pair<BallId, BallId>> pairs;
    for (BallId i = 0; i + 1 < n; ++i) pairs.emplace_back(i, i + 1);
    bond_pairs(w, spec, pairs);
    return w;
}

double prepare_at_fraction(World& w, double fraction)
{
    w.settings.dt_fixed = 1e-300;   // passes any check; the fraction may exceed the estimate
    prepare(w);
    w.settings.dt_fixed = 0.0;
    w.settings.dt_safety = fraction;
    return follow_estimate(w).dt;   // dt = fraction x the estimate
}

namespace {

Mat3 skew(const Vec3& r)
{
    Mat3 s;
    s << 0.0, -r.z(), r.y(), r.z(), 0.0, -r.x(), -r.y(), r.x(), 0.0;
    return s;
}

// Adds one pair spring set: force channels (normal k_n, shear k_s) on the relative
// displacement of the contact point, moment channels (twist k_t, bending k_b) on
// the relative rotation. Delta u = u_a + theta_a x r_a - u_b - theta_b x r_b (§0.3).
void add_pair(Eigen::MatrixXd& k, const std::vector<int>& block, const World& w, BallId a, BallId b,
              double k_n, double k_s, double k_b, double k_t)
{
    const Ball& A = w.balls[a];
    const Ball& B = w.balls[b];
    const Vec3 ab = B.position - A.position;
    const double d = ab.norm();
    const Vec3 n = ab / d;
    const double gap = d - A.radius - B.radius;
    const Vec3 r_a = (A.radius + 0.5 * gap) * n;
    const Vec3 r_b = -(B.radius + 0.5 * gap) * n;
    const Mat3 nn = n * n.transpose();
    const Mat3 tt = Mat3::Identity() - nn;
    Eigen::Matrix<double, 6, 6> d_loc = Eigen::Matrix<double, 6, 6>::Zero();
    d_loc.topLeftCorner<3, 3>() = k_n * nn + k_s * tt;
    d_loc.bottomRightCorner<3, 3>() = k_t * nn + k_b * tt;
    Eigen::Matrix<double, 6, 12> bm = Eigen::Matrix<double, 6, 12>::Zero();
    bm.block<3, 3>(0, 0) = Mat3::Identity();
    bm.block<3, 3>(0, 3) = -skew(r_a);   // theta x r = -r x theta
    bm.block<3, 3>(0, 6) = -Mat3::Identity();
    bm.block<3, 3>(0, 9) = skew(r_b);
    bm.block<3, 3>(3, 3) = Mat3::Identity();
    bm.block<3, 3>(3, 9) = -Mat3::Identity();
    const Eigen::Matrix<double, 12, 12> kp = bm.transpose() * d_loc * bm;
    const int blk[2] = {block[a], block[b]};
    for (int p = 0; p < 2; ++p)
        for (int q = 0; q < 2; ++q) {
            if (blk[p] < 0 || blk[q] < 0) continue;   // fixed ball: its DOF are prescribed zero
            k.block<6, 6>(6 * blk[p], 6 * blk[q]) += kp.block<6, 6>(6 * p, 6 * q);
        }
}

}  // namespace

LinearModel linear_model(const World& w)
{
    LinearModel m;
    std::vector<int> block(w.balls.size(), -1);
    for (std::size_t i = 0; i < w.balls.size(); ++i)
        if (!w.balls[i].fixed) {
            block[i] = static_cast<int>(m.ball_of.size());
            m.ball_of.push_back(static_cast<BallId>(i));
        }
    const int n = 6 * static_cast<int>(m.ball_of.size());
    m.stiffness = Eigen::MatrixXd::Zero(n, n);
    m.mass = Eigen::VectorXd::Zero(n);
    for (std::size_t k = 0; k < m.ball_of.size(); ++k) {
        const Ball& b = w.balls[m.ball_of[k]];
        m.mass.segment<3>(6 * k).setConstant(b.mass);
        m.mass.segment<3>(6 * k + 3).setConstant(b.inertia);
    }
    for (const auto& bond : w.bonds) {
        const PairStiffness s = ParallelBond::stiffness(bond.params);
        add_pair(m.stiffness, block, w, bond.a, bond.b, s.normal, s.shear, s.bending, s.twisting);
    }
    if (w.ball_ball_law == BallBallLaw::linear)
        for (BallId a = 0; a < static_cast<BallId>(w.balls.size()); ++a)
            for (BallId b = a + 1; b < static_cast<BallId>(w.balls.size()); ++b) {
                const double d = (w.balls[b].position - w.balls[a].position).norm();
                if (d >= w.balls[a].radius + w.balls[b].radius) continue;
                const LinearContact::Params p = linear_contact_params(w.springs_of(a), w.springs_of(b));
                add_pair(m.stiffness, block, w, a, b, p.k_n, p.k_s, 0.0, 0.0);
            }
    return m;
}

namespace {
Eigen::VectorXd generalized_eigenvalues(const LinearModel& m)
{
    const Eigen::MatrixXd mass = m.mass.asDiagonal();
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(m.stiffness, mass, Eigen::EigenvaluesOnly);
    return es.eigenvalues();
}
}  // namespace

double omega_max(const LinearModel& m) { return std::sqrt(generalized_eigenvalues(m).maxCoeff()); }

double omega_min(const LinearModel& m)
{
    const Eigen::VectorXd e = generalized_eigenvalues(m);
    const double tol = 1e-10 * e.maxCoeff();
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i < e.size(); ++i)
        if (e[i] > tol) best = std::min(best, e[i]);
    return std::sqrt(best);
}

double condition_number(const Eigen::MatrixXd& k)
{
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(k, Eigen::EigenvaluesOnly);
    return es.eigenvalues().maxCoeff() / es.eigenvalues().minCoeff();
}

}  // namespace adem::test
