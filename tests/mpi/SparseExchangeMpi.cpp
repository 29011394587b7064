// Communicator::exchange, both forms (the receive counts known, and found by the nonblocking
// consensus), under mpirun on 1, 2 and 3 processes, on sparse patterns every process derives
// from one seed: empty exchanges back to back, a process that sends nothing, a process's bytes
// to itself, pairs that send in one exchange and not in the next (so the consensus's
// consecutive exchanges meet: with one tag for all of them instead of two alternating, 3
// processes take the next exchange's messages for this one's), and messages of more than 1 MiB. Every received buffer must have
// the sender's byte count and every byte as the sender wrote it.
// The root prints "sparse exchange ok" when every check passed on every process.
#include "parallel/Communicator.hpp"

#include <cstdint>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

using namespace shizuku::parallel;

namespace {

// What rank `from` sends rank `to` in exchange `round`, byte i: known to both sides.
char byteOf(int round, int from, int to, std::size_t i) {
    std::uint64_t h = (static_cast<std::uint64_t>(round) << 40) ^ (static_cast<std::uint64_t>(from) << 20) ^
                      static_cast<std::uint64_t>(to) ^ (i * 0x9e3779b97f4a7c15ULL);
    h ^= h >> 31;
    h *= 0xbf58476d1ce4e5b9ULL;
    h ^= h >> 29;
    return static_cast<char>(h & 0xff);
}

// bytes[from][to] of one exchange.
using Pattern = std::vector<std::vector<std::size_t>>;

Pattern emptyPattern(int size) { return Pattern(size, std::vector<std::size_t>(size, 0)); }

// A random sparse pattern: each pair sends with probability `density` (self included), one
// process (chosen at random) sends nothing, and with `large` one pair sends more than 1 MiB.
Pattern randomPattern(int size, std::mt19937_64& rng, double density, bool large) {
    Pattern b = emptyPattern(size);
    std::uniform_real_distribution<double> u(0, 1);
    std::uniform_int_distribution<std::size_t> bytes(1, 4000);
    const int silent = std::uniform_int_distribution<int>(0, size - 1)(rng);
    for (int p = 0; p < size; ++p) {
        for (int q = 0; q < size; ++q) {
            if (u(rng) < density) b[p][q] = bytes(rng);
        }
    }
    b[silent].assign(size, 0);
    if (large) {
        const int from = std::uniform_int_distribution<int>(0, size - 1)(rng);
        const int to = (from + 1) % size;
        b[from][to] = (3u << 19) + 17; // 1.5 MiB and a bit
        b[to][to] = (1u << 20) + 3;    // more than 1 MiB to itself
    }
    return b;
}

struct Check {
    bool ok = true;
    void operator()(bool pass, const std::string& what) {
        if (!pass) std::printf("FAIL (rank %d): %s\n", Communicator::world().rank(), what.c_str());
        ok = ok && pass;
    }
};

// One exchange of `pattern` (round `round`), with the counts known or not; checks what arrived.
void exchangeAndCheck(const Communicator& comm, const Pattern& pattern, int round, bool knownCounts, Check& check) {
    const int me = comm.rank(), size = comm.size();
    std::vector<std::vector<char>> send(size);
    for (int q = 0; q < size; ++q) {
        send[q].resize(pattern[me][q]);
        for (std::size_t i = 0; i < send[q].size(); ++i) send[q][i] = byteOf(round, me, q, i);
    }
    std::vector<std::size_t> expected(size);
    for (int p = 0; p < size; ++p) expected[p] = pattern[p][me];
    const std::vector<std::vector<char>> got = knownCounts ? comm.exchange(send, expected) : comm.exchange(send);
    const std::string where = "exchange " + std::to_string(round) + (knownCounts ? " (counts known)" : " (consensus)");
    check(got.size() == static_cast<std::size_t>(size), where + ": one buffer per process");
    if (got.size() != static_cast<std::size_t>(size)) return;
    for (int p = 0; p < size; ++p) {
        check(got[p].size() == expected[p], where + ": " + std::to_string(got[p].size()) + " bytes from rank " +
                                                 std::to_string(p) + ", expected " + std::to_string(expected[p]));
        std::size_t wrong = 0;
        for (std::size_t i = 0; i < got[p].size() && i < expected[p]; ++i) wrong += got[p][i] != byteOf(round, p, me, i);
        check(wrong == 0, where + ": " + std::to_string(wrong) + " wrong bytes from rank " + std::to_string(p));
    }
}

} // namespace

int main(int argc, char** argv) {
    MpiSession session(argc, argv);
    const Communicator& comm = Communicator::world();
    Check check;
    std::mt19937_64 rng(20100109);
    std::vector<Pattern> patterns;
    patterns.push_back(emptyPattern(comm.size())); // empty exchanges back to back
    patterns.push_back(emptyPattern(comm.size()));
    for (int k = 0; k < 40; ++k) patterns.push_back(randomPattern(comm.size(), rng, k % 2 ? 0.2 : 0.6, k % 10 == 3));
    patterns.push_back(emptyPattern(comm.size()));
    // Each form alone over every pattern (consecutive exchanges of one form), then alternating.
    int round = 0;
    for (bool known : {false, true}) {
        for (const Pattern& p : patterns) exchangeAndCheck(comm, p, round++, known, check);
    }
    for (const Pattern& p : patterns) {
        exchangeAndCheck(comm, p, round++, false, check);
        exchangeAndCheck(comm, p, round++, true, check);
    }
    const bool ok = !comm.any(!check.ok);
    if (comm.root() && ok) std::printf("sparse exchange ok (%d exchanges)\n", round);
    return ok ? 0 : 1;
}
