#pragma once
// The processes of a distributed run and what they do together: reductions, gathers, the
// exchange of byte buffers. The only interface to MPI in the project (Communicator.cpp is the one
// file that includes <mpi.h>); built without MPI, or started without mpirun, it is one process
// and every operation is the identity, so the code above it needs no #ifdef.
#include <cstdint>
#include <cstring>
#include <span>
#include <type_traits>
#include <vector>

namespace shizuku::parallel {

class Communicator {
public:
    // Every process of the run (MPI_COMM_WORLD once MpiSession has initialised MPI; else one).
    static Communicator& world();

    int rank() const { return rank_; }
    int size() const { return size_; }
    bool root() const { return rank_ == 0; }
    bool distributed() const { return size_ > 1; }

    double min(double v) const;
    double max(double v) const;
    double sum(double v) const;
    std::uint64_t sum(std::uint64_t v) const;
    bool any(bool v) const;
    // Element-wise min or max of an array, in place.
    void min(std::span<double> v) const;
    void max(std::span<double> v) const;

    // Every process's bytes, concatenated in rank order; counts[r]: rank r's byte count.
    std::vector<char> allgather(const std::vector<char>& mine, std::vector<std::size_t>* counts = nullptr) const;
    // send[q] goes to rank q; returns what each rank sent to this one. A message per nonempty
    // buffer and none else (O(partners), not O(P)); the end is found by a nonblocking barrier.
    std::vector<std::vector<char>> exchange(const std::vector<std::vector<char>>& send) const;
    // The same when each rank's byte count is known (recvBytes[q] from rank q, which must be what
    // rank q sends): only the messages, no barrier.
    std::vector<std::vector<char>> exchange(const std::vector<std::vector<char>>& send,
                                            const std::vector<std::size_t>& recvBytes) const;
    // The root's bytes on every process.
    void broadcast(std::vector<char>& bytes) const;
    // Every process's bytes on the root (in rank order), nothing elsewhere.
    std::vector<std::vector<char>> gather(const std::vector<char>& mine) const;
    // Ends every process at once with `code` (an error seen by one process only).
    [[noreturn]] void abort(int code) const;
    // Element-wise sum of an integer array, in place (exact and order-free: ExactSum's words).
    void sum(std::span<std::int64_t> v) const;

    // Typed forms for arrays of plain values.
    template <class T> std::vector<T> allgather(const std::vector<T>& mine) const {
        static_assert(std::is_trivially_copyable_v<T>);
        return fromBytes<T>(allgather(toBytes(mine)));
    }
    template <class T> static std::vector<char> toBytes(const std::vector<T>& v) {
        std::vector<char> b(v.size() * sizeof(T));
        if (!b.empty()) std::memcpy(b.data(), v.data(), b.size());
        return b;
    }
    template <class T> static std::vector<T> fromBytes(const std::vector<char>& b) {
        std::vector<T> v(b.size() / sizeof(T));
        if (!v.empty()) std::memcpy(v.data(), b.data(), v.size() * sizeof(T));
        return v;
    }

    // The sum over the lower ranks (0 on rank 0: an exclusive prefix sum, MPI_Exscan), and the
    // element-wise sum of an array over every process, in place (DistributedSort, Decomposition).
    std::uint64_t exscan(std::uint64_t v) const;
    double exscan(double v) const;
    void sum(std::span<double> v) const;
    // The exchange between every pair from one buffer into one: `send` holds the bytes for rank
    // 0, then for rank 1, ... (sendBytes[q] for rank q); returns what every rank sent to this
    // one, in rank order, recvBytes[q] from rank q. An empty recvBytes is filled in (one
    // MPI_Alltoall of the counts more); a given one is the count each rank sends.
    std::vector<char> alltoallv(std::span<const char> send, const std::vector<std::size_t>& sendBytes,
                                std::vector<std::size_t>& recvBytes) const;
    // Point to point, for the start-up's scatter of shares (ScatterShares.hpp): `bytes` (at most
    // 2 GiB; the caller sends large arrays in chunks) to rank `to`, or from rank `from` into `data`,
    // which the receiver sized. Messages between two ranks arrive in the order they were sent.
    // A single process has no other rank: both throw std::logic_error.
    void send(int to, const void* data, std::size_t bytes) const;
    void receive(int from, void* data, std::size_t bytes) const;

private:
    friend class MpiSession;
    int rank_ = 0, size_ = 1;
};

// MPI_Init and MPI_Finalize around an application's main, when it was started by mpirun (or
// another MPI launcher, seen from its environment); otherwise nothing, and the run is serial.
class MpiSession {
public:
    MpiSession(int& argc, char**& argv);
    ~MpiSession();
    MpiSession(const MpiSession&) = delete;
    MpiSession& operator=(const MpiSession&) = delete;

private:
    bool initialised_ = false;
};

} // namespace shizuku::parallel
