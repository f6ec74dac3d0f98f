#include "detect/neighbour_list.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace adem {

std::vector<std::pair<BallId, BallId>> find_close_pairs(const std::vector<Ball>& balls, double skin, int threads)
{
    std::vector<std::pair<BallId, BallId>> pairs;
    const auto n = static_cast<BallId>(balls.size());
    if (n < 2) return pairs;

    Vec3 lo = balls[0].position, hi = balls[0].position;
    double r_max = 0.0;
    for (const Ball& b : balls) {
        lo = lo.cwiseMin(b.position);
        hi = hi.cwiseMax(b.position);
        r_max = std::max(r_max, b.radius);
    }
    // Cell edge: no pair closer than 2 r_max + skin spans more than one cell. Cap the
    // grid at about 8 cells per ball so a sparse scene cannot allocate a huge grid.
    double edge = 2.0 * r_max + skin;
    const Vec3 extent = (hi - lo).cwiseMax(Vec3::Constant(edge));
    while ((extent / edge).array().ceil().prod() > 8.0 * n + 27.0) edge *= 1.5;
    const Eigen::Vector3i dims = ((extent / edge).array().floor().cast<int>() + 1).matrix();

    auto cell_of = [&](const Vec3& x) {
        Eigen::Vector3i c = ((x - lo) / edge).array().floor().cast<int>().matrix();
        return c.cwiseMax(Eigen::Vector3i::Zero()).cwiseMin(dims - Eigen::Vector3i::Ones()).eval();
    };
    auto index_of = [&](const Eigen::Vector3i& c) { return (c.z() * dims.y() + c.y()) * dims.x() + c.x(); };

    // Counting sort of balls into cells: cell k holds order[start[k] .. start[k+1]).
    const int n_cells = dims.prod();
    std::vector<int> start(n_cells + 1, 0), cell(n);
    for (BallId i = 0; i < n; ++i) ++start[(cell[i] = index_of(cell_of(balls[i].position))) + 1];
    for (int k = 0; k < n_cells; ++k) start[k + 1] += start[k];
    std::vector<BallId> order(n);
    {
        std::vector<int> fill(start.begin(), start.end() - 1);
        for (BallId i = 0; i < n; ++i) order[fill[cell[i]]++] = i;
    }

    // Ball i's partners j > i, sorted, appended to `out`: rows in ball order, so the list is
    // sorted by (i, j). Blocks of rows run on threads into their own lists, joined in order.
    auto row = [&](BallId i, std::vector<BallId>& near, std::vector<std::pair<BallId, BallId>>& out) {
        const Eigen::Vector3i c = cell_of(balls[i].position);
        near.clear();
        for (int dz = -1; dz <= 1; ++dz)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const Eigen::Vector3i k = c + Eigen::Vector3i(dx, dy, dz);
                    if ((k.array() < 0).any() || (k.array() >= dims.array()).any()) continue;
                    const int id = index_of(k);
                    for (int s = start[id]; s < start[id + 1]; ++s) {
                        const BallId j = order[s];
                        if (j <= i) continue;
                        if (balls[i].clump >= 0 && balls[j].clump == balls[i].clump) continue;   // one rigid body
                        const double reach = balls[i].radius + balls[j].radius + skin;
                        if ((balls[j].position - balls[i].position).squaredNorm() < reach * reach)
                            near.push_back(j);
                    }
                }
        std::sort(near.begin(), near.end());
        for (BallId j : near) out.emplace_back(i, j);
    };
    const int blocks = threads > 1 && static_cast<std::size_t>(n) > parallel_threshold ? 4 * threads : 1;
    std::vector<std::vector<std::pair<BallId, BallId>>> block_pairs(blocks);
#pragma omp parallel for schedule(dynamic) num_threads(threads) if (blocks > 1)
    for (int k = 0; k < blocks; ++k) {
        std::vector<BallId> near;
        const BallId first = static_cast<BallId>(static_cast<std::int64_t>(n) * k / blocks);
        const BallId last = static_cast<BallId>(static_cast<std::int64_t>(n) * (k + 1) / blocks);
        for (BallId i = first; i < last; ++i) row(i, near, block_pairs[k]);
    }
    std::size_t total = 0;
    for (const auto& b : block_pairs) total += b.size();
    pairs.reserve(total);
    for (const auto& b : block_pairs) pairs.insert(pairs.end(), b.begin(), b.end());
    return pairs;
}

bool detection_is_stale(const World& w)
{
    if (w.needs_detection) return true;
    double ball_move2 = 0.0;   // a maximum: the same in any order
    const auto n = static_cast<std::int64_t>(w.balls.size());
#pragma omp parallel for schedule(static) num_threads(w.settings.threads) \
    if (w.settings.threads > 1 && w.balls.size() > parallel_threshold) reduction(max : ball_move2)
    for (std::int64_t i = 0; i < n; ++i)
        ball_move2 = std::max(ball_move2, (w.balls[i].position - w.positions_at_detection[i]).squaredNorm());
    const double ball_move = std::sqrt(ball_move2);
    if (w.detects_ball_pairs() && 2.0 * ball_move >= w.skin) return true;
    if (w.ball_wall_law)
        for (std::size_t k = 0; k < w.walls.size(); ++k)
            if (ball_move + (w.walls[k].point - w.wall_points_at_detection[k]).norm() >= w.skin) return true;
    return false;
}

namespace {

// Merge the new key list with the old set: states of surviving pairs are kept.
template <class Pair, class Key, class MakeKey, class Make>
std::vector<Pair> merge_pairs(const std::vector<Pair>& old, const std::vector<Key>& keys,
                              MakeKey key_of, Make make)
{
    std::vector<Pair> out;
    out.reserve(keys.size());
    std::size_t o = 0;
    for (const Key& k : keys) {
        while (o < old.size() && key_of(old[o]) < k) ++o;
        if (o < old.size() && key_of(old[o]) == k) out.push_back(old[o]);
        else out.push_back(make(k));
    }
    return out;
}

// Whether (a, b) is an intact bond of either set (both sorted by (a, b)).
bool bonded(const World& w, const std::pair<BallId, BallId>& k)
{
    const auto in = [&](const auto& set) {
        const auto it = std::lower_bound(set.begin(), set.end(), k,
                                         [](const auto& p, const auto& key) { return std::pair(p.a, p.b) < key; });
        return it != set.end() && it->a == k.first && it->b == k.second;
    };
    return in(w.bonds) || in(w.burgers_bonds);
}

// The ball-ball keys of the scene's law: the close pairs, less the bonded ones under bond_only.
std::vector<std::pair<BallId, BallId>> ball_ball_keys(const World& w)
{
    auto keys = find_close_pairs(w.balls, w.skin, w.settings.threads);
    if (w.settings.bond_only && w.bond_count() > 0)
        keys.erase(std::remove_if(keys.begin(), keys.end(), [&](const auto& k) { return bonded(w, k); }), keys.end());
    return keys;
}

BallPair<LinearContact> fresh_linear_contact(const World& w, const std::pair<BallId, BallId>& k)
{
    BallPair<LinearContact> c;
    c.a = k.first;
    c.b = k.second;
    c.params = linear_contact_params(w.springs_of(k.first), w.springs_of(k.second));
    return c;
}

BallPair<BurgersContact> fresh_burgers_contact(const World& w, const std::pair<BallId, BallId>& k)
{
    BallPair<BurgersContact> c;
    c.a = k.first;
    c.b = k.second;
    const double mu = std::min(w.springs_of(k.first).friction, w.springs_of(k.second).friction);
    c.params = burgers_contact_params(w.burgers_contact.normal, w.burgers_contact.shear_ratio, mu);
    return c;
}

}  // namespace

void drop_bonded_contacts(World& w)
{
    const auto drop = [&](auto& set) {
        set.erase(std::remove_if(set.begin(), set.end(), [&](const auto& c) { return bonded(w, {c.a, c.b}); }),
                  set.end());
    };
    drop(w.contacts);
    drop(w.burgers_contacts);
    w.scratch.contacts.terms.detection = -1;
    w.scratch.burgers_contacts.terms.detection = -1;
}

void add_fresh_contacts(World& w, const std::vector<std::pair<BallId, BallId>>& pairs)
{
    const auto add = [&](auto& set, auto make) {
        const auto key = [](const auto& c) { return std::pair(c.a, c.b); };
        std::vector<std::pair<BallId, BallId>> keys;
        keys.reserve(set.size() + pairs.size());
        for (const auto& c : set) keys.push_back(key(c));
        keys.insert(keys.end(), pairs.begin(), pairs.end());
        std::sort(keys.begin(), keys.end());
        keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
        set = merge_pairs(set, keys, key, make);
    };
    if (w.ball_ball_law == BallBallLaw::linear)
        add(w.contacts, [&](const auto& k) { return fresh_linear_contact(w, k); });
    else if (w.ball_ball_law == BallBallLaw::burgers)
        add(w.burgers_contacts, [&](const auto& k) { return fresh_burgers_contact(w, k); });
    w.scratch.contacts.terms.detection = -1;
    w.scratch.burgers_contacts.terms.detection = -1;
}

void update_neighbour_lists(World& w)
{
    if (w.skin <= 0.0) {
        double r_min = w.balls.empty() ? 1.0 : w.balls[0].radius;
        for (const Ball& b : w.balls) r_min = std::min(r_min, b.radius);
        w.skin = w.settings.skin > 0.0 ? w.settings.skin : 0.1 * r_min;
    }

    if (w.ball_ball_law == BallBallLaw::linear) {
        w.contacts = merge_pairs(
            w.contacts, ball_ball_keys(w), [](const BallPair<LinearContact>& c) { return std::pair(c.a, c.b); },
            [&](const std::pair<BallId, BallId>& k) { return fresh_linear_contact(w, k); });
    } else if (w.ball_ball_law == BallBallLaw::burgers) {
        w.burgers_contacts = merge_pairs(
            w.burgers_contacts, ball_ball_keys(w), [](const BallPair<BurgersContact>& c) { return std::pair(c.a, c.b); },
            [&](const std::pair<BallId, BallId>& k) { return fresh_burgers_contact(w, k); });
    }

    if (w.ball_wall_law) {
        // Each ball's flag per wall on threads; the keys then in (wall, ball) order.
        const auto n = static_cast<std::int64_t>(w.balls.size());
        std::vector<char> near(w.walls.size() * w.balls.size());
#pragma omp parallel for schedule(static) num_threads(w.settings.threads) \
    if (w.settings.threads > 1 && w.balls.size() > parallel_threshold)
        for (std::int64_t i = 0; i < n; ++i)
            for (std::size_t k = 0; k < w.walls.size(); ++k) {
                double h;
                Vec3 normal;
                w.walls[k].surface(w.balls[i].position, h, normal);
                near[k * w.balls.size() + i] = h - w.balls[i].radius < w.skin;
            }
        std::vector<std::pair<WallId, BallId>> keys;
        for (WallId k = 0; k < static_cast<WallId>(w.walls.size()); ++k)
            for (BallId i = 0; i < static_cast<BallId>(w.balls.size()); ++i)
                if (near[k * w.balls.size() + i]) keys.emplace_back(k, i);
        w.wall_contacts = merge_pairs(
            w.wall_contacts, keys, [](const WallPair<LinearContact>& c) { return std::pair(c.wall, c.ball); },
            [&](const std::pair<WallId, BallId>& k) {
                const Wall& wall = w.walls[k.first];
                WallPair<LinearContact> c;
                c.wall = k.first;
                c.ball = k.second;
                c.params = linear_contact_params(w.springs_of(k.second), {wall.k_n, wall.k_s, wall.friction});
                return c;
            });
    }

    w.positions_at_detection.resize(w.balls.size());
    for (std::size_t i = 0; i < w.balls.size(); ++i) w.positions_at_detection[i] = w.balls[i].position;
    w.wall_points_at_detection.resize(w.walls.size());
    for (std::size_t k = 0; k < w.walls.size(); ++k) w.wall_points_at_detection[k] = w.walls[k].point;
    w.needs_detection = false;
    ++w.detections;
}

}  // namespace adem
