#include "sim/parallel/mpi_halo.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "sim/parallel/partition.hpp"

namespace sim::parallel {
namespace {

template <class T>
void append_bytes(std::vector<std::byte>& out, const T& value) {
  const auto* b = reinterpret_cast<const std::byte*>(&value);
  out.insert(out.end(), b, b + sizeof(T));
}
template <class T>
T read_bytes(const std::byte*& in) {
  T value;
  std::memcpy(static_cast<void*>(&value), in, sizeof(T));
  in += sizeof(T);
  return value;
}

/// Squared distance from x to the box [lo, hi] (0 inside; an empty box, lo > hi, is infinitely far).
template <int D>
double distance2(const Vec<D>& x, const Vec<D>& lo, const Vec<D>& hi) {
  double d2 = 0;
  for (int a = 0; a < D; ++a) {
    if (lo[a] > hi[a]) return std::numeric_limits<double>::infinity();
    const double d = std::max({lo[a] - x[a], 0.0, x[a] - hi[a]});
    d2 += d * d;
  }
  return d2;
}

}  // namespace

template <int D>
MpiHalo<D>::MpiHalo(const Communicator& comm, double skin_fraction)
    : comm_(comm), skin_fraction_(skin_fraction) {}

template <int D>
double MpiHalo<D>::sum(double local) const {
  // Summed in process order on every process: the same bits everywhere, whatever MPI's reduction
  // tree would do.
  std::vector<std::byte> mine;
  append_bytes(mine, local);
  double total = 0;
  for (const auto& b : comm_.allgather(mine)) {
    const std::byte* in = b.data();
    total += read_bytes<double>(in);
  }
  return total;
}

template <int D>
bool MpiHalo<D>::any(bool failed_here) const {
  return comm_.max(failed_here ? 1.0 : 0.0) > 0;
}

template <int D>
void MpiHalo<D>::distribute(Particles<D>& p, double support) {
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i)
    if (p.id[i] != static_cast<std::int64_t>(i))
      throw std::logic_error("MpiHalo::distribute: particle ids must be their index in the scene's set");
  all_ = p;
  // Zoltan cuts the set; each process hands it an equal slice of the points (all hold all of them)
  // and everyone learns every particle's owner.
  const int ranks = comm_.size(), me = comm_.rank();
  const std::size_t lo = n * me / ranks, hi = n * (me + 1) / ranks;
  std::vector<std::array<double, 3>> points;
  std::vector<std::int64_t> ids;
  for (std::size_t i = lo; i < hi; ++i) {
    std::array<double, 3> x{};
    for (int a = 0; a < D; ++a) x[a] = p.x[i][a];
    points.push_back(x);
    ids.push_back(p.id[i]);
  }
  const std::vector<int> slice_owner =
      partition_rcb(comm_, points, ids, std::vector<double>(points.size(), 1.0));
  std::vector<std::byte> mine(slice_owner.size() * sizeof(int));
  if (!slice_owner.empty()) std::memcpy(mine.data(), slice_owner.data(), mine.size());
  std::vector<int> owner;
  for (const auto& b : comm_.allgather(mine)) {
    const std::size_t count = b.size() / sizeof(int);
    const std::size_t at = owner.size();
    owner.resize(at + count);
    if (count) std::memcpy(owner.data() + at, b.data(), b.size());
  }
  if (owner.size() != n) throw std::logic_error("MpiHalo::distribute: the partition lost particles");
  // Keep mine, in id order.
  std::vector<std::size_t> keep;
  for (std::size_t i = 0; i < n; ++i)
    if (owner[i] == me) keep.push_back(i);
  Particles<D>::for_each_field([&](const char*, auto field) {
    auto& v = p.*field;
    if (v.empty()) return;
    std::decay_t<decltype(v)> kept;
    kept.reserve(keep.size());
    for (std::size_t i : keep) kept.push_back(v[i]);
    v = std::move(kept);
  });
  if (!p.flaw_begin.empty()) {
    std::vector<std::uint32_t> begin{0};
    std::vector<double> strain;
    for (std::size_t i : keep) {
      strain.insert(strain.end(), all_.flaw_strain.begin() + all_.flaw_begin[i],
                    all_.flaw_strain.begin() + all_.flaw_begin[i + 1]);
      begin.push_back(static_cast<std::uint32_t>(strain.size()));
    }
    p.flaw_begin = std::move(begin);
    p.flaw_strain = std::move(strain);
  }
  p.ghosts = 0;
  select_ghosts(p, support);
}

template <int D>
void MpiHalo<D>::drop_ghosts(Particles<D>& p) const {
  // The owned count is fixed (nothing migrates): after a rollback or a load the arrays may have
  // lengths of different layouts, their first `owned` entries are always the owned particles'.
  const std::size_t owned = first_ghost_;
  Particles<D>::for_each_field([&](const char*, auto field) {
    if (!(p.*field).empty()) (p.*field).resize(owned);
  });
  if (!p.flaw_begin.empty()) {
    p.flaw_begin.resize(owned + 1);
    p.flaw_strain.resize(p.flaw_begin[owned]);
  }
  p.ghosts = 0;
}

template <int D>
void MpiHalo<D>::select_ghosts(Particles<D>& p, double support) {
  const int ranks = comm_.size(), me = comm_.rank();
  const std::size_t owned = p.owned();
  skin_ = skin_fraction_ * support;
  const double reach2 = (support + skin_) * (support + skin_);
  // Every process's box (empty when it owns nothing).
  Vec<D> lo = Vec<D>::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (std::size_t i = 0; i < owned; ++i) lo = lo.cwiseMin(p.x[i]), hi = hi.cwiseMax(p.x[i]);
  std::vector<std::byte> box;
  append_bytes(box, lo);
  append_bytes(box, hi);
  const auto boxes = comm_.allgather(box);
  // Send every process my particles within reach of its box, with their state (the fields the
  // scene has: those of the full set, the same on every process even when one holds no particle).
  send_.assign(ranks, {});
  std::vector<std::vector<std::byte>> out(ranks);
  for (int r = 0; r < ranks; ++r) {
    if (r == me) continue;
    const std::byte* in = boxes[r].data();
    const Vec<D> rlo = read_bytes<Vec<D>>(in), rhi = read_bytes<Vec<D>>(in);
    for (std::size_t i = 0; i < owned; ++i)
      if (distance2<D>(p.x[i], rlo, rhi) < reach2) {
        send_[r].push_back(static_cast<std::uint32_t>(i));
        append_bytes(out[r], p.id[i]);
        for_each_state_field<D>([&](const char*, auto field) {
          if (!(all_.*field).empty()) append_bytes(out[r], (p.*field)[i]);
        });
      }
  }
  const auto in = comm_.exchange(out);
  // Append the ghosts process by process: fixed data from the scene's set, state from the owner.
  std::size_t record = sizeof(std::int64_t);
  for_each_state_field<D>([&](const char*, auto field) {
    if (!(all_.*field).empty()) record += sizeof(typename std::decay_t<decltype(p.*field)>::value_type);
  });
  received_.assign(ranks, 0);
  for (int r = 0; r < ranks; ++r) {
    if (in[r].size() % record != 0)
      throw std::runtime_error(fmt::format(
          "ghost message from process {} is {} bytes, not whole records of {}", r, in[r].size(), record));
    received_[r] = in[r].size() / record;
    const std::byte* at = in[r].data();
    for (std::size_t g = 0; g < received_[r]; ++g) {
      const auto id = read_bytes<std::int64_t>(at);
      if (id < 0 || static_cast<std::size_t>(id) >= all_.size())
        throw std::runtime_error(
            fmt::format("ghost id {} from process {} is not a particle of the scene", id, r));
      const auto k = static_cast<std::size_t>(id);
      Particles<D>::for_each_field([&](const char*, auto field) {
        auto& v = p.*field;
        const auto& from = all_.*field;
        if (v.empty() && from.empty()) return;  // not in this scene (or derived, none held yet)
        using T = typename std::decay_t<decltype(v)>::value_type;
        T value;
        if (from.empty())  // derived each step (e.g. the gradient correction): refreshed before use
          std::memset(static_cast<void*>(&value), 0, sizeof(T));
        else
          value = from[k];
        v.push_back(value);
      });
      for_each_state_field<D>([&](const char*, auto field) {
        auto& v = p.*field;
        if (!(all_.*field).empty()) v.back() = read_bytes<typename std::decay_t<decltype(v)>::value_type>(at);
      });
      if (!p.flaw_begin.empty()) {
        p.flaw_strain.insert(p.flaw_strain.end(), all_.flaw_strain.begin() + all_.flaw_begin[k],
                             all_.flaw_strain.begin() + all_.flaw_begin[k + 1]);
        p.flaw_begin.push_back(static_cast<std::uint32_t>(p.flaw_strain.size()));
      }
      ++p.ghosts;
    }
  }
  reference_ = p.x;
  first_ghost_ = owned;
  ++version_;
  ++selections_;
}

template <int D>
bool MpiHalo<D>::update(Particles<D>& p, double support) {
  const double limit2 = 0.25 * skin_ * skin_;
  bool moved = reference_.size() != p.size();
  for (std::size_t i = 0; i < p.size() && !moved; ++i)
    moved = !((p.x[i] - reference_[i]).squaredNorm() <= limit2);
  if (!any(moved)) return false;
  drop_ghosts(p);
  select_ghosts(p, support);
  return true;
}

template <int D>
void MpiHalo<D>::rebuild(Particles<D>& p, double support) {
  drop_ghosts(p);
  select_ghosts(p, support);
}

template <int D>
void MpiHalo<D>::refresh(std::initializer_list<FieldBytes> fields) {
  const int ranks = comm_.size();
  std::size_t record = 0;
  for (const auto& f : fields) record += f.size;
  std::vector<std::vector<std::byte>> out(ranks);
  for (int r = 0; r < ranks; ++r) {
    out[r].resize(send_[r].size() * record);
    std::byte* at = out[r].data();
    for (std::uint32_t i : send_[r])
      for (const auto& f : fields) {
        std::memcpy(at, f.data + i * f.size, f.size);
        at += f.size;
      }
  }
  const auto in = comm_.exchange(out);
  // Ghosts follow the owned particles, process by process, in the order they were sent.
  std::size_t ghost = first_ghost_;
  for (int r = 0; r < ranks; ++r) {
    if (in[r].size() != received_[r] * record)
      throw std::runtime_error(fmt::format("ghost refresh from process {}: {} bytes, expected {}", r,
                                           in[r].size(), received_[r] * record));
    const std::byte* at = in[r].data();
    for (std::size_t g = 0; g < received_[r]; ++g, ++ghost)
      for (const auto& f : fields) {
        std::memcpy(f.data + ghost * f.size, at, f.size);
        at += f.size;
      }
  }
}

template <int D>
std::vector<double> MpiHalo<D>::gather_by_id(const std::vector<std::int64_t>& ids,
                                             const std::vector<double>& values,
                                             std::size_t components) const {
  if (values.size() != ids.size() * components)
    throw std::logic_error("gather_by_id: values are not components per id");
  std::vector<std::byte> mine;
  mine.reserve(ids.size() * (sizeof(std::int64_t) + components * sizeof(double)));
  for (std::size_t i = 0; i < ids.size(); ++i) {
    append_bytes(mine, ids[i]);
    for (std::size_t c = 0; c < components; ++c) append_bytes(mine, values[i * components + c]);
  }
  const std::vector<std::byte> all = comm_.gather_to_root(mine);
  if (comm_.rank() != 0) return {};
  const std::size_t record = sizeof(std::int64_t) + components * sizeof(double);
  const std::size_t n = all.size() / record;
  std::vector<double> out(n * components);
  std::vector<char> seen(n, 0);
  const std::byte* at = all.data();
  for (std::size_t r = 0; r < n; ++r) {
    const auto id = read_bytes<std::int64_t>(at);
    if (id < 0 || static_cast<std::size_t>(id) >= n || seen[id])
      throw std::logic_error(
          fmt::format("gather_by_id: particle id {} missing, repeated or out of range", id));
    seen[id] = 1;
    for (std::size_t c = 0; c < components; ++c) out[id * components + c] = read_bytes<double>(at);
  }
  return out;
}

template class MpiHalo<2>;
template class MpiHalo<3>;

}  // namespace sim::parallel
