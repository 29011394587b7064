#include "parallel/Communicator.hpp"

#include <cstdlib>
#include <limits>
#include <numeric>
#include <stdexcept>

#ifdef SHIZUKU_HAVE_MPI
#include <mpi.h>
#endif

namespace shizuku::parallel {

Communicator& Communicator::world() {
    static Communicator w;
    return w;
}

#ifdef SHIZUKU_HAVE_MPI

namespace {
// Whether a launcher started this process (then MPI_Init connects it to the others). A process
// started alone stays serial and never initialises MPI: no cost, no launcher needed.
bool startedByLauncher() {
    for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE", "PMI_RANK"}) {
        if (std::getenv(v)) return true;
    }
    return false;
}
double reduce(double v, MPI_Op op) {
    double r = v;
    MPI_Allreduce(&v, &r, 1, MPI_DOUBLE, op, MPI_COMM_WORLD);
    return r;
}
std::vector<int> displacements(const std::vector<int>& counts) {
    std::vector<int> d(counts.size(), 0);
    for (std::size_t r = 1; r < counts.size(); ++r) d[r] = d[r - 1] + counts[r - 1];
    return d;
}
void checkSize(std::size_t bytes) {
    if (bytes > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
        throw std::runtime_error("a message of more than 2 GiB between processes: use more processes");
    }
}
} // namespace

MpiSession::MpiSession(int& argc, char**& argv) {
    if (!startedByLauncher()) return;
    MPI_Init(&argc, &argv);
    initialised_ = true;
    Communicator& w = Communicator::world();
    MPI_Comm_rank(MPI_COMM_WORLD, &w.rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &w.size_);
}

MpiSession::~MpiSession() {
    if (initialised_) MPI_Finalize();
}

double Communicator::min(double v) const { return size_ > 1 ? reduce(v, MPI_MIN) : v; }
double Communicator::max(double v) const { return size_ > 1 ? reduce(v, MPI_MAX) : v; }
double Communicator::sum(double v) const { return size_ > 1 ? reduce(v, MPI_SUM) : v; }
std::uint64_t Communicator::sum(std::uint64_t v) const {
    if (size_ == 1) return v;
    std::uint64_t r = 0;
    MPI_Allreduce(&v, &r, 1, MPI_UINT64_T, MPI_SUM, MPI_COMM_WORLD);
    return r;
}
bool Communicator::any(bool v) const {
    if (size_ == 1) return v;
    int a = v ? 1 : 0, r = 0;
    MPI_Allreduce(&a, &r, 1, MPI_INT, MPI_LOR, MPI_COMM_WORLD);
    return r != 0;
}
void Communicator::min(std::span<double> v) const {
    if (size_ > 1) MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD);
}
void Communicator::max(std::span<double> v) const {
    if (size_ > 1) MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
}

std::vector<char> Communicator::allgather(const std::vector<char>& mine, std::vector<std::size_t>* counts) const {
    if (size_ == 1) {
        if (counts) *counts = {mine.size()};
        return mine;
    }
    checkSize(mine.size());
    int n = static_cast<int>(mine.size());
    std::vector<int> c(size_);
    MPI_Allgather(&n, 1, MPI_INT, c.data(), 1, MPI_INT, MPI_COMM_WORLD);
    const std::vector<int> d = displacements(c);
    checkSize(static_cast<std::size_t>(d.back()) + c.back());
    std::vector<char> all(static_cast<std::size_t>(d.back()) + c.back());
    MPI_Allgatherv(mine.data(), n, MPI_BYTE, all.data(), c.data(), d.data(), MPI_BYTE, MPI_COMM_WORLD);
    if (counts) counts->assign(c.begin(), c.end());
    return all;
}

// The exchanges cost one message per partner, not a collective over every process (O(P)): a
// halo or a migration touches a few neighbours whatever the number of processes. Messages of
// zero bytes are not sent; a process's bytes to itself are copied.
namespace {
// Tags of the exchanges, apart from the start-up's point-to-point messages (pointToPointTag).
constexpr int knownCountsTag = 72;
constexpr int consensusTags[2] = {73, 74};
// How many exchanges without known counts this process has run: every process runs the same
// sequence (they are collective), so the count, and the tag it picks, agree across processes.
std::uint64_t consensusExchanges = 0;
} // namespace

std::vector<std::vector<char>> Communicator::exchange(const std::vector<std::vector<char>>& send) const {
    if (size_ == 1) return send;
    // Nonblocking consensus (Hoefler, Siebert & Lumsdaine, PPoPP 2010): a synchronous send to each
    // partner, which completes only once the partner has matched it; receive whatever arrives;
    // once all of this process's sends are matched, join a nonblocking barrier; the exchange is
    // over when the barrier completes, as then every process's sends were matched: nothing of
    // this exchange is still on its way. Cost: one message per partner plus the barrier
    // (O(log P) latency).
    //
    // Consecutive exchanges: a process leaves the barrier once every process has joined it, and
    // may send its next exchange's messages to a process still receiving this one's (that one
    // joined the barrier but has not seen it complete). The next exchange's messages carry the
    // other of two tags, so they wait for it. Two tags suffice: a process can be at most one
    // exchange ahead of any other, as it starts exchange k + 2 only after exchange k + 1's barrier
    // completed, which needs every process to have left exchange k.
    for (const auto& s : send) checkSize(s.size());
    const int tag = consensusTags[consensusExchanges++ % 2];
    std::vector<std::vector<char>> got(size_);
    got[rank_] = send[rank_];
    std::vector<MPI_Request> sends;
    for (int q = 0; q < size_; ++q) {
        if (q == rank_ || send[q].empty()) continue;
        sends.emplace_back();
        MPI_Issend(send[q].data(), static_cast<int>(send[q].size()), MPI_BYTE, q, tag, MPI_COMM_WORLD, &sends.back());
    }
    MPI_Request barrier = MPI_REQUEST_NULL;
    bool inBarrier = false;
    for (;;) {
        int arrived = 0;
        MPI_Message message;
        MPI_Status status;
        MPI_Improbe(MPI_ANY_SOURCE, tag, MPI_COMM_WORLD, &arrived, &message, &status);
        if (arrived) {
            int bytes = 0;
            MPI_Get_count(&status, MPI_BYTE, &bytes);
            std::vector<char>& in = got[status.MPI_SOURCE];
            in.resize(static_cast<std::size_t>(bytes));
            MPI_Mrecv(in.data(), bytes, MPI_BYTE, &message, MPI_STATUS_IGNORE);
            continue;
        }
        int done = 0;
        if (inBarrier) {
            MPI_Test(&barrier, &done, MPI_STATUS_IGNORE);
            if (done) break;
        } else {
            MPI_Testall(static_cast<int>(sends.size()), sends.data(), &done, MPI_STATUSES_IGNORE);
            if (done) {
                MPI_Ibarrier(MPI_COMM_WORLD, &barrier);
                inBarrier = true;
            }
        }
    }
    return got;
}

std::vector<std::vector<char>> Communicator::exchange(const std::vector<std::vector<char>>& send,
                                                      const std::vector<std::size_t>& recvBytes) const {
    if (size_ == 1) return send;
    // Both sides know who sends how much: a receive posted for each nonzero count, a send for each
    // nonempty buffer, no collective. Messages between two processes on one tag are matched in
    // the order they were sent, so consecutive exchanges cannot mix.
    for (int q = 0; q < size_; ++q) {
        checkSize(send[q].size());
        checkSize(recvBytes[q]);
    }
    std::vector<std::vector<char>> got(size_);
    got[rank_] = send[rank_];
    std::vector<MPI_Request> requests;
    for (int q = 0; q < size_; ++q) {
        if (q == rank_ || recvBytes[q] == 0) continue;
        got[q].resize(recvBytes[q]);
        requests.emplace_back();
        MPI_Irecv(got[q].data(), static_cast<int>(recvBytes[q]), MPI_BYTE, q, knownCountsTag, MPI_COMM_WORLD,
                  &requests.back());
    }
    for (int q = 0; q < size_; ++q) {
        if (q == rank_ || send[q].empty()) continue;
        requests.emplace_back();
        MPI_Isend(send[q].data(), static_cast<int>(send[q].size()), MPI_BYTE, q, knownCountsTag, MPI_COMM_WORLD,
                  &requests.back());
    }
    MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
    return got;
}

void Communicator::broadcast(std::vector<char>& bytes) const {
    if (size_ == 1) return;
    std::uint64_t n = bytes.size();
    MPI_Bcast(&n, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD);
    checkSize(n);
    bytes.resize(n);
    MPI_Bcast(bytes.data(), static_cast<int>(n), MPI_BYTE, 0, MPI_COMM_WORLD);
}

std::vector<std::vector<char>> Communicator::gather(const std::vector<char>& mine) const {
    if (size_ == 1) return {mine};
    checkSize(mine.size());
    int n = static_cast<int>(mine.size());
    std::vector<int> c(size_);
    MPI_Gather(&n, 1, MPI_INT, c.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
    std::vector<int> d = displacements(c);
    std::vector<char> all(root() ? static_cast<std::size_t>(d.back()) + c.back() : 0);
    MPI_Gatherv(mine.data(), n, MPI_BYTE, all.data(), c.data(), d.data(), MPI_BYTE, 0, MPI_COMM_WORLD);
    std::vector<std::vector<char>> got;
    if (!root()) return got;
    got.resize(size_);
    for (int q = 0; q < size_; ++q) got[q].assign(all.begin() + d[q], all.begin() + d[q] + c[q]);
    return got;
}

void Communicator::abort(int code) const {
    if (size_ > 1) MPI_Abort(MPI_COMM_WORLD, code);
    std::exit(code);
}

std::uint64_t Communicator::exscan(std::uint64_t v) const {
    if (size_ == 1) return 0;
    std::uint64_t r = 0;
    MPI_Exscan(&v, &r, 1, MPI_UINT64_T, MPI_SUM, MPI_COMM_WORLD);
    return rank_ == 0 ? 0 : r; // undefined on rank 0
}
double Communicator::exscan(double v) const {
    if (size_ == 1) return 0.0;
    double r = 0;
    MPI_Exscan(&v, &r, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    return rank_ == 0 ? 0.0 : r;
}
void Communicator::sum(std::span<double> v) const {
    if (size_ > 1) MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
}
std::vector<char> Communicator::alltoallv(std::span<const char> send, const std::vector<std::size_t>& sendBytes,
                                          std::vector<std::size_t>& recvBytes) const {
    if (size_ == 1) {
        recvBytes = sendBytes;
        return {send.begin(), send.end()};
    }
    std::vector<int> sc(size_), rc(size_);
    for (int q = 0; q < size_; ++q) {
        checkSize(sendBytes[q]);
        sc[q] = static_cast<int>(sendBytes[q]);
    }
    checkSize(send.size());
    if (recvBytes.empty()) {
        MPI_Alltoall(sc.data(), 1, MPI_INT, rc.data(), 1, MPI_INT, MPI_COMM_WORLD);
        recvBytes.assign(rc.begin(), rc.end());
    }
    std::size_t total = 0;
    for (int q = 0; q < size_; ++q) {
        checkSize(recvBytes[q]);
        rc[q] = static_cast<int>(recvBytes[q]);
        total += recvBytes[q];
    }
    checkSize(total);
    const std::vector<int> sd = displacements(sc), rd = displacements(rc);
    std::vector<char> in(total);
    MPI_Alltoallv(send.data(), sc.data(), sd.data(), MPI_BYTE, in.data(), rc.data(), rd.data(), MPI_BYTE, MPI_COMM_WORLD);
    return in;
}
void Communicator::sum(std::span<std::int64_t> v) const {
    if (size_ == 1) return;
    checkSize(v.size());
    MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), MPI_INT64_T, MPI_SUM, MPI_COMM_WORLD);
}
namespace {
constexpr int pointToPointTag = 71; // the only point-to-point messages: the start-up's shares
}
void Communicator::send(int to, const void* data, std::size_t bytes) const {
    if (to == rank_ || to < 0 || to >= size_) throw std::logic_error("Communicator::send to an invalid rank");
    checkSize(bytes);
    MPI_Send(data, static_cast<int>(bytes), MPI_BYTE, to, pointToPointTag, MPI_COMM_WORLD);
}
void Communicator::receive(int from, void* data, std::size_t bytes) const {
    if (from == rank_ || from < 0 || from >= size_) throw std::logic_error("Communicator::receive from an invalid rank");
    checkSize(bytes);
    MPI_Recv(data, static_cast<int>(bytes), MPI_BYTE, from, pointToPointTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
}

#else // one process

MpiSession::MpiSession(int&, char**&) {}
MpiSession::~MpiSession() = default;
double Communicator::min(double v) const { return v; }
double Communicator::max(double v) const { return v; }
double Communicator::sum(double v) const { return v; }
std::uint64_t Communicator::sum(std::uint64_t v) const { return v; }
bool Communicator::any(bool v) const { return v; }
void Communicator::min(std::span<double>) const {}
void Communicator::max(std::span<double>) const {}
std::vector<char> Communicator::allgather(const std::vector<char>& mine, std::vector<std::size_t>* counts) const {
    if (counts) *counts = {mine.size()};
    return mine;
}
std::vector<std::vector<char>> Communicator::exchange(const std::vector<std::vector<char>>& send) const { return send; }
std::vector<std::vector<char>> Communicator::exchange(const std::vector<std::vector<char>>& send,
                                                      const std::vector<std::size_t>&) const {
    return send;
}
void Communicator::broadcast(std::vector<char>&) const {}
std::vector<std::vector<char>> Communicator::gather(const std::vector<char>& mine) const { return {mine}; }
void Communicator::abort(int code) const { std::exit(code); }
std::uint64_t Communicator::exscan(std::uint64_t) const { return 0; }
double Communicator::exscan(double) const { return 0.0; }
void Communicator::sum(std::span<double>) const {}
std::vector<char> Communicator::alltoallv(std::span<const char> send, const std::vector<std::size_t>& sendBytes,
                                          std::vector<std::size_t>& recvBytes) const {
    recvBytes = sendBytes;
    return {send.begin(), send.end()};
}
void Communicator::sum(std::span<std::int64_t>) const {}
void Communicator::send(int, const void*, std::size_t) const {
    throw std::logic_error("Communicator::send in a single process");
}
void Communicator::receive(int, void*, std::size_t) const {
    throw std::logic_error("Communicator::receive in a single process");
}

#endif

} // namespace shizuku::parallel
