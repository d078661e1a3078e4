// The engine's history stores (repose/history_store.hpp) against the plain out-of-place merge the engine used
// before: every entry of a rebuilt list holds its pair's old history, new pairs a fresh one, across block
// boundaries and with the list growing and shrinking; the wall pool's entries come fresh and follow compaction;
// a pair's stored history holds its four laws' state and nothing else (the added cohesion's is kept apart).
#define BOOST_TEST_MODULE history_store
#include <boost/test/unit_test.hpp>

#include "contact_laws/combination.hpp"
#include "contact_laws/laws.hpp"
#include "repose/history_store.hpp"

#include <algorithm>
#include <random>
#include <set>
#include <utility>
#include <vector>

using namespace soildem;

namespace {
struct Tagged {  // a history that remembers which pair it belongs to
    long pair = -1;
    double value = 0;
};
using Pair = std::pair<int, int>;

std::vector<Pair> random_list(std::mt19937& rng, int particles, std::size_t n) {
    std::uniform_int_distribution<int> pick(0, particles - 1);
    std::set<Pair> s;
    while (s.size() < n) {
        int i = pick(rng), j = pick(rng);
        if (i == j) continue;
        if (i > j) std::swap(i, j);
        s.insert({i, j});
    }
    return {s.begin(), s.end()};
}
}  // namespace

BOOST_AUTO_TEST_CASE(carry_over_matches_the_out_of_place_merge) {
    std::mt19937 rng(7);
    PairHistories<Tagged> store;
    std::vector<Pair> old;
    // sizes cross the 1024-entry blocks up and down, and include the empty list
    for (std::size_t n : {0, 5, 1023, 1024, 1025, 3000, 2999, 100, 4100, 0, 2048}) {
        std::vector<Pair> now = random_list(rng, 200, n);
        if (!old.empty() && n > 0)  // keep a share of the old pairs, as a rebuild does
            for (std::size_t k = 0; k < old.size() && k < n; k += 2) now[k] = old[k];
        std::sort(now.begin(), now.end());
        now.erase(std::unique(now.begin(), now.end()), now.end());
        // the reference: the merge into a new vector, as the engine did it
        std::vector<Tagged> expected(now.size());
        std::vector<int> from(now.size(), -1);
        std::size_t o = 0;
        for (std::size_t k = 0; k < now.size(); ++k) {
            while (o < old.size() && old[o] < now[k]) ++o;
            if (o < old.size() && old[o] == now[k]) {
                from[k] = static_cast<int>(o);
                expected[k] = store[o];
            }
        }
        store.carry_over(from);
        BOOST_TEST_REQUIRE(store.size() == now.size());
        std::size_t wrong = 0;
        for (std::size_t k = 0; k < now.size(); ++k)
            wrong += store[k].pair != expected[k].pair || store[k].value != expected[k].value;
        BOOST_TEST(wrong == 0u);
        // each pair's history now says so (and carries a value), for the next round
        for (std::size_t k = 0; k < now.size(); ++k) {
            if (store[k].pair >= 0) BOOST_TEST(store[k].pair == now[k].first * 1000L + now[k].second);
            store[k] = {now[k].first * 1000L + now[k].second, 0.5 * static_cast<double>(k)};
        }
        old = now;
    }
}

BOOST_AUTO_TEST_CASE(wall_entries_come_fresh_and_follow_compaction) {
    WallHistories<Tagged> walls(6);
    BOOST_TEST(walls.find(2) == nullptr);
    walls.take(2) = {{42, 1.5}, 1};
    walls.take(4).history.pair = 7;
    BOOST_TEST(walls.in_use() == 2u);
    BOOST_TEST(walls.take(2).history.pair == 42);  // taking again returns the same entry
    walls.give_back(2);
    BOOST_TEST(walls.find(2) == nullptr);
    const auto& again = walls.take(5);  // reuses 2's entry, cleared
    BOOST_TEST(again.history.pair == -1);
    BOOST_TEST(again.reached == 0);
    // compaction: particles 0, 4, 5 survive as 0, 1, 2
    walls.renumber({0, -1, -1, -1, 1, 2}, 3);
    BOOST_TEST(walls.find(1) != nullptr);
    BOOST_TEST(walls.find(1)->history.pair == 7);
    BOOST_TEST(walls.find(2) != nullptr);
    BOOST_TEST(walls.find(0) == nullptr);
    BOOST_TEST(walls.in_use() == 2u);
}

// Issue 12's memory goal (1 kB a particle, histories counted): what the engine stores per pair of
// HSD-mindlin-linear + rolling C is Mindlin's state (three vectors, three numbers and two flags: 3 x 24 + 3 x 8
// + 8 with padding = 104 bytes) and rolling C's moment (24 bytes); HSD's and the linear cohesion's are empty.
// The added cohesion's 24 bytes (a bridge flag, a JKR neck) are not among them: the engine holds them in a store
// of their own, which exists only in a run that adds cohesion.
BOOST_AUTO_TEST_CASE(a_pair_stores_only_its_laws_histories) {
    using Model = Combination<HertzSpringDashpot, MindlinDeresiewicz, LinearCohesion, ElasticPlasticRolling>;
    BOOST_TEST(sizeof(Model::LawHistories) == 104u + 24u);
    BOOST_TEST(sizeof(Model::History) == sizeof(Model::LawHistories) + sizeof(AddedCohesion::History));
    BOOST_TEST(sizeof(AddedCohesion::History) == 24u);
}
