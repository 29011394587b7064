#include "parallel/Collective.hpp"

#include "parallel/DistributedSearch.hpp"

#include <stdexcept>

namespace shizuku::parallel {

bool Collective::root() const { return !dist_ || dist_->communicator().root(); }

const Communicator& Collective::communicator() const {
    return dist_ ? dist_->communicator() : Communicator::world();
}

DistributedSearch& Collective::halo() const {
    if (!halo_) throw std::logic_error("Collective: a halo exchange through a read-only distribution");
    return *halo_;
}

void Collective::updateGhosts(Particles& p, const std::vector<std::string>& names) const {
    p.updateGhosts(names);
    if (dist_) halo().exchange(p, names);
}

void Collective::refreshRemote(Particles& p, const std::vector<std::string>& names) const {
    if (dist_) halo().exchange(p, names);
}

double Collective::broadcast(double v) const {
    if (!dist_) return v;
    std::vector<char> bytes = Communicator::toBytes(std::vector<double>{v});
    dist_->communicator().broadcast(bytes);
    return Communicator::fromBytes<double>(bytes).at(0);
}

double Collective::max(double v) const { return dist_ ? dist_->communicator().max(v) : v; }

bool Collective::any(bool v) const { return dist_ ? dist_->communicator().any(v) : v; }

std::uint64_t Collective::serialIndex(const Particles& p, std::size_t s) const {
    if (dist_) return serialIndexOf(dist_->keys()[s]);
    return s < p.size() ? s : p.ghostOwner(s);
}

std::uint64_t Collective::serialOrder(std::size_t s) const { return dist_ ? dist_->keys()[s] : s; }

double Collective::sum(std::span<const double> terms) const {
    ExactSum s;
    s.add(terms);
    sum(std::span<ExactSum>(&s, 1));
    return s.value();
}

void Collective::sum(std::span<ExactSum> sums) const {
    if (!dist_ || !dist_->communicator().distributed()) return;
    std::vector<std::int64_t> words;
    words.reserve(sums.size() * ExactSum::words);
    for (const ExactSum& s : sums) {
        const auto w = s.toWords();
        words.insert(words.end(), w.begin(), w.end());
    }
    dist_->communicator().sum(words);
    for (std::size_t k = 0; k < sums.size(); ++k) {
        sums[k] = ExactSum::fromWords(std::span<const std::int64_t>(words).subspan(k * ExactSum::words, ExactSum::words));
    }
}

void Collective::toRemoteGhosts(const Particles& p, std::vector<double>& perSlot) const {
    if (dist_) halo().toRemoteGhosts(p, perSlot);
}

} // namespace shizuku::parallel
