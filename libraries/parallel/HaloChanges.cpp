#include "parallel/HaloChanges.hpp"

#include "parallel/DistributedSearch.hpp"

#include "core/FieldNames.hpp"

#include <cstring>

namespace shizuku::parallel {

void HaloChanges::reset(const Particles& p, const std::vector<std::vector<std::uint32_t>>& sendTo) {
    sent_.clear();
    remember(p, p.fieldNames(), sendTo);
}

void HaloChanges::remember(const Particles& p, const std::vector<std::string>& names,
                           const std::vector<std::vector<std::uint32_t>>& sendTo) {
    for (const auto& name : names) {
        const Field& f = p.field(name);
        for (int c = 0; c < f.components(); ++c) {
            auto& sent = sent_[name][static_cast<std::size_t>(c)];
            sent.resize(sendTo.size());
            for (std::size_t q = 0; q < sendTo.size(); ++q) {
                sent[q].resize(sendTo[q].size());
                for (std::size_t k = 0; k < sendTo[q].size(); ++k) sent[q][k] = f.data[c][sendTo[q][k]];
            }
        }
    }
}

void HaloChanges::drifted(const Particles& p, const std::vector<std::string>& names, const std::string& position,
                          const std::vector<std::vector<std::uint32_t>>& sendTo) {
    const std::size_t n = p.size();
    for (const auto& name : names) {
        const Field& f = p.field(name);
        const bool moves = name == position;
        for (int c = 0; c < f.components(); ++c) {
            auto& toAll = sent_[name][static_cast<std::size_t>(c)];
            for (std::size_t q = 0; q < sendTo.size() && q < toAll.size(); ++q) {
                std::vector<double>& sent = toAll[q];
                if (sent.size() != sendTo[q].size()) continue; // unknown: the next exchange sends all
                for (std::size_t k = 0; k < sent.size(); ++k) {
                    const std::size_t s = sendTo[q][k];
                    if (s < n) {
                        sent[k] = f.data[c][s];
                    } else if (!moves) {
                        sent[k] = f.data[c][p.ghostOwner(s)]; // the image's copy of its particle's value
                    }
                }
            }
        }
    }
}

void HaloChanges::encode(const Particles& p, const std::vector<std::string>& names, int q,
                         const std::vector<std::uint32_t>& slots, std::vector<char>& out) {
    struct Column {
        const double* data;
        std::vector<double>* sent;
        bool known; // else never sent since the build: send all
    };
    const std::size_t m = slots.size();
    std::vector<Column> columns;
    for (const auto& name : names) {
        const Field& f = p.field(name);
        for (int c = 0; c < f.components(); ++c) {
            auto& toAll = sent_[name][static_cast<std::size_t>(c)];
            if (toAll.size() <= static_cast<std::size_t>(q)) toAll.resize(static_cast<std::size_t>(q) + 1);
            std::vector<double>& sent = toAll[static_cast<std::size_t>(q)];
            const bool known = sent.size() == m;
            sent.resize(m);
            columns.push_back({f.data[c].data(), &sent, known});
        }
    }
    const std::size_t slotMask = out.size(), columnBytes = (columns.size() + 7) / 8;
    out.resize(slotMask + (m + 7) / 8, 0);
    for (std::size_t k = 0; k < m; ++k) {
        const std::size_t mask = out.size();
        out.resize(mask + columnBytes, 0);
        bool any = false;
        for (std::size_t c = 0; c < columns.size(); ++c) {
            const double v = columns[c].data[slots[k]];
            double& sent = (*columns[c].sent)[k];
            if (columns[c].known && sameBits(v, sent)) continue;
            out[mask + c / 8] = static_cast<char>(out[mask + c / 8] | (1 << (c % 8)));
            const char* b = reinterpret_cast<const char*>(&v);
            out.insert(out.end(), b, b + sizeof v);
            sent = v;
            any = true;
        }
        if (!any) {
            out.resize(mask); // nothing of this slot changed: its bit stays clear
        } else {
            out[slotMask + k / 8] = static_cast<char>(out[slotMask + k / 8] | (1 << (k % 8)));
        }
    }
}

void HaloChanges::decode(Particles& p, const std::vector<std::string>& names, std::size_t first, std::size_t count,
                         const std::vector<char>& in) {
    std::vector<double*> columns;
    for (const auto& name : names) {
        Field& f = p.field(name);
        for (int c = 0; c < f.components(); ++c) columns.push_back(f.data[c].data());
    }
    const std::size_t columnBytes = (columns.size() + 7) / 8;
    const char* slotMask = in.data();
    const char* at = slotMask + (count + 7) / 8;
    for (std::size_t k = 0; k < count; ++k) {
        if (!(slotMask[k / 8] & (1 << (k % 8)))) continue;
        const char* mask = at;
        at += columnBytes;
        for (std::size_t c = 0; c < columns.size(); ++c) {
            if (!(mask[c / 8] & (1 << (c % 8)))) continue;
            std::memcpy(&columns[c][first + k], at, sizeof(double));
            at += sizeof(double);
        }
    }
}

void DistributedSearch::exchangeChanges(Particles& p, const std::vector<std::string>& names) {
    std::vector<std::vector<char>> send(comm_.size());
    for (int q = 0; q < comm_.size() && q < static_cast<int>(sendTo_.size()); ++q) {
        if (q == comm_.rank() || sendTo_[q].empty()) continue;
        sent_.encode(p, names, q, sendTo_[q], send[q]);
        bytesSent_ += send[q].size();
    }
    const std::vector<std::vector<char>> got = comm_.exchange(send);
    std::size_t first = recvFirst_;
    for (int q = 0; q < comm_.size(); ++q) {
        const std::size_t count = q < static_cast<int>(recvCount_.size()) ? recvCount_[q] : 0;
        if (count > 0) HaloChanges::decode(p, names, first, count, got[q]);
        first += count;
    }
}

void DistributedSearch::driftRemoteGhosts(Particles& p, const std::function<void(std::size_t, std::size_t, bool)>& drift,
                                          const std::vector<std::string>& written) {
    // Runs of remote ghosts that are copies of real particles or periodic images, in slot order.
    const std::size_t last = recvFirst_ + recvTotal_;
    for (std::size_t first = recvFirst_; first < last;) {
        const bool image = isImageKey(keys_[first]);
        std::size_t end = first + 1;
        while (end < last && isImageKey(keys_[end]) == image) ++end;
        drift(first, end, !image);
        first = end;
    }
    if (remember_) sent_.drifted(p, written, field::position, sendTo_);
}

} // namespace shizuku::parallel
