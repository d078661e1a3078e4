// The neighbour search (repose/neighbour_list.hpp) against the all-pairs search it replaces: the same pairs, in
// (i, j) order, on random spheres of two sizes with dead ones among them, for the smallest cell and a coarser one;
// a non-finite position is refused with the particle's index.
#define BOOST_TEST_MODULE neighbour_list
#include <boost/test/unit_test.hpp>

#include "repose/neighbour_list.hpp"

#include <random>
#include <utility>

using namespace soildem;

namespace {

Particles random_spheres(int n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> at(0, 0.04), size(2e-3, 2.5e-3);
    Particles p;
    for (int k = 0; k < n; ++k) {
        p.add(Vec3(at(rng), at(rng), at(rng)), size(rng), 2650, 0);
        if (k % 7 == 3) p.alive.back() = 0;  // removed particles keep their index and take no pair
    }
    return p;
}

std::vector<std::pair<int, int>> all_pairs(const Particles& p, double range, double skin) {
    std::vector<std::pair<int, int>> out;
    for (std::size_t i = 0; i < p.size(); ++i)
        for (std::size_t j = i + 1; j < p.size(); ++j) {
            if (!p.alive[i] || !p.alive[j]) continue;
            const double reach = p.radius[i] + p.radius[j] + range + skin;
            if ((p.x[j] - p.x[i]).squaredNorm() < reach * reach) out.emplace_back(static_cast<int>(i), static_cast<int>(j));
        }
    return out;
}

}  // namespace

BOOST_AUTO_TEST_CASE(the_cells_find_every_pair_the_all_pairs_search_finds) {
    const double range = 0.3e-3, skin = 0.5e-3;
    for (unsigned seed : {1u, 2u, 3u}) {
        const Particles p = random_spheres(600, seed);
        const auto expected = all_pairs(p, range, skin);
        BOOST_TEST_REQUIRE(expected.size() > 100u);  // dense enough to mean something
        for (double cell : {2 * 2.5e-3 + range + skin, 12e-3}) {
            std::vector<int> pi, pj;
            find_pairs(p, cell, range, skin, 0, pi, pj);
            std::vector<std::pair<int, int>> found;
            for (std::size_t k = 0; k < pi.size(); ++k) found.emplace_back(pi[k], pj[k]);
            BOOST_TEST((found == expected), "seed " << seed << ", cell " << cell << ": " << found.size() << " pairs, all-pairs "
                                                    << expected.size());
        }
    }
}

BOOST_AUTO_TEST_CASE(a_non_finite_position_is_refused) {
    Particles p = random_spheres(20, 4);
    p.x[5].x() = std::nan("");
    std::vector<int> pi, pj;
    try {
        find_pairs(p, 6e-3, 0, 0.5e-3, 0.25, pi, pj);
        BOOST_FAIL("no refusal");
    } catch (const Unstable& e) {
        BOOST_TEST(std::string(e.what()).find("particle 5 has a non-finite position at t = 0.25") != std::string::npos, e.what());
    }
}
