#include "sim/parallel/mpi_halo.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "sim/parallel/partition.hpp"

namespace sim::parallel {

/// Reads one message value by value; a message that ends inside a value is an error, not a read
/// past its end.
struct MessageReader {
  const std::byte* at;
  const std::byte* end;
  explicit MessageReader(const std::vector<std::byte>& message)
      : at(message.data()), end(at + message.size()) {}
  bool done() const { return at == end; }
  template <class T>
  T read() {
    if (static_cast<std::size_t>(end - at) < sizeof(T))
      throw std::runtime_error("a message between processes ends inside a particle");
    T value;
    std::memcpy(static_cast<void*>(&value), at, sizeof(T));
    at += sizeof(T);
    return value;
  }
};

namespace {

template <class T>
void append_bytes(std::vector<std::byte>& out, const T& value) {
  const auto* b = reinterpret_cast<const std::byte*>(&value);
  out.insert(out.end(), b, b + sizeof(T));
}
/// Records (id, then `components` values) of the given particles, each to the process
/// destination(id) picks.
template <class Destination>
std::vector<std::vector<std::byte>> records_by_destination(const std::vector<std::int64_t>& ids,
                                                           const std::vector<double>& values,
                                                           std::size_t components, int ranks,
                                                           Destination destination) {
  if (values.size() != ids.size() * components)
    throw std::logic_error("values by id: values are not components per id");
  std::vector<std::vector<std::byte>> out(ranks);
  for (std::size_t i = 0; i < ids.size(); ++i) {
    auto& o = out[destination(ids[i])];
    append_bytes(o, ids[i]);
    for (std::size_t c = 0; c < components; ++c) append_bytes(o, values[i * components + c]);
  }
  return out;
}

/// The values of ids [begin, begin + n) from the records received, in id order; every id must
/// arrive exactly once.
std::vector<double> values_of_records(const std::vector<std::vector<std::byte>>& received,
                                      std::size_t components, std::int64_t begin, std::size_t n) {
  std::vector<double> values(n * components);
  std::vector<char> seen(n, 0);
  std::size_t got = 0;
  for (const auto& buffer : received)
    for (MessageReader in(buffer); !in.done(); ++got) {
      const auto id = in.read<std::int64_t>();
      const auto k = static_cast<std::size_t>(id - begin);
      if (id < begin || k >= n || seen[k])
        throw std::logic_error(fmt::format("values by id: particle id {} repeated or out of range", id));
      seen[k] = 1;
      for (std::size_t c = 0; c < components; ++c) values[k * components + c] = in.read<double>();
    }
  if (got != n) throw std::logic_error(fmt::format("values by id: {} of {} particles arrived", got, n));
  return values;
}

/// Keep rows `rows` (indices, in the order given) of every field and of the flaw lists.
template <int D>
void keep_rows(Particles<D>& p, const std::vector<std::size_t>& rows) {
  Particles<D>::for_each_field([&](const char*, auto field) {
    auto& v = p.*field;
    if (v.empty()) return;
    std::decay_t<decltype(v)> kept;
    kept.reserve(rows.size());
    for (std::size_t i : rows) kept.push_back(v[i]);
    v = std::move(kept);
  });
  if (!p.flaw_begin.empty()) {
    std::vector<std::uint32_t> begin{0};
    std::vector<double> strain;
    for (std::size_t i : rows) {
      strain.insert(strain.end(), p.flaw_strain.begin() + p.flaw_begin[i],
                    p.flaw_strain.begin() + p.flaw_begin[i + 1]);
      begin.push_back(static_cast<std::uint32_t>(strain.size()));
    }
    p.flaw_begin = std::move(begin);
    p.flaw_strain = std::move(strain);
  }
}

/// The owner of each of this process's particles [begin, end) by the run's next cut.
template <int D>
std::vector<int> owners(RcbCuts& cuts, const Particles<D>& p, std::size_t begin, std::size_t end,
                        const std::vector<double>& work, Numbering numbering) {
  std::vector<std::array<double, 3>> points;
  std::vector<std::int64_t> ids;
  for (std::size_t i = begin; i < end; ++i) {
    std::array<double, 3> x{};
    for (int a = 0; a < D; ++a) x[a] = p.x[i][a];
    points.push_back(x);
    ids.push_back(p.id[i]);
  }
  return cuts(points, ids, work, numbering);
}

}  // namespace

template <int D>
MpiHalo<D>::MpiHalo(const Communicator& comm, double skin_fraction, RebalanceRule rule)
    : comm_(comm), skin_fraction_(skin_fraction), rule_(rule), cuts_(std::make_unique<RcbCuts>(comm)) {}

template <int D>
MpiHalo<D>::~MpiHalo() = default;

template <int D>
double MpiHalo<D>::sum(double local) const {
  // Summed in process order on every process: the same bits everywhere, whatever MPI's reduction
  // tree would do.
  std::vector<std::byte> mine;
  append_bytes(mine, local);
  double total = 0;
  for (const auto& b : comm_.allgather(mine)) total += MessageReader(b).read<double>();
  return total;
}

template <int D>
bool MpiHalo<D>::any(bool failed_here) const {
  return comm_.max(failed_here ? 1.0 : 0.0) > 0;
}

template <int D>
HaloCounts MpiHalo<D>::counts() const {
  return {selections_, recuts_, comm_.sum(migrated_)};
}

template <int D>
double MpiHalo<D>::distance2_to_box(const Vec<D>& x, const Vec<D>& lo, const Vec<D>& hi) const {
  // 0 inside; an empty box (lo > hi: a process that owns nothing) is infinitely far. On a periodic
  // axis the nearest image counts, as in the neighbour search.
  double d2 = 0;
  for (int a = 0; a < D; ++a) {
    if (lo[a] > hi[a]) return std::numeric_limits<double>::infinity();
    auto gap = [&](double c) { return std::max({lo[a] - c, 0.0, c - hi[a]}); };
    double d = gap(x[a]);
    if (box_.periodic[a]) {
      const double length = box_.max[a] - box_.min[a];
      d = std::min({d, gap(x[a] - length), gap(x[a] + length)});
    }
    d2 += d * d;
  }
  return d2;
}

template <int D>
void MpiHalo<D>::agree_on_fields(const Particles<D>& p) {
  // A process that holds no particle has every array empty, yet must pack and unpack what the
  // others hold: the fields present anywhere, agreed on by all.
  std::vector<std::byte> mine;
  Particles<D>::for_each_field(
      [&](const char*, auto field) { mine.push_back(std::byte(!(p.*field).empty())); });
  mine.push_back(std::byte(!p.flaw_begin.empty()));
  present_.assign(mine.size(), 0);
  for (const auto& theirs : comm_.allgather(mine))
    for (std::size_t f = 0; f < theirs.size(); ++f) present_[f] |= theirs[f] != std::byte{0};
}

template <int D>
void MpiHalo<D>::pack(const Particles<D>& p, std::size_t i, std::vector<std::byte>& out) const {
  std::size_t f = 0;
  Particles<D>::for_each_field([&](const char*, auto field) {
    if (present_[f++]) append_bytes(out, (p.*field)[i]);
  });
  if (present_[f]) {
    const std::uint32_t count = p.flaw_begin[i + 1] - p.flaw_begin[i];
    append_bytes(out, count);
    for (std::uint32_t k = p.flaw_begin[i]; k < p.flaw_begin[i + 1]; ++k) append_bytes(out, p.flaw_strain[k]);
  }
}

template <int D>
void MpiHalo<D>::unpack(MessageReader& in, Particles<D>& p) const {
  const std::size_t n = p.size();
  std::size_t f = 0;
  Particles<D>::for_each_field([&](const char* name, auto field) {
    auto& v = p.*field;
    if (!present_[f++]) return;
    if (v.size() != n)
      throw std::logic_error(
          fmt::format("MpiHalo: field {} holds {} values for {} particles", name, v.size(), n));
    v.push_back(in.read<typename std::decay_t<decltype(v)>::value_type>());
  });
  if (present_[f]) {
    if (p.flaw_begin.size() != n + 1) {
      if (n != 0 || !p.flaw_begin.empty())
        throw std::logic_error(
            fmt::format("MpiHalo: {} flaw offsets for {} particles", p.flaw_begin.size(), n));
      p.flaw_begin.push_back(0);
    }
    const auto count = in.read<std::uint32_t>();
    for (std::uint32_t k = 0; k < count; ++k) p.flaw_strain.push_back(in.read<double>());
    p.flaw_begin.push_back(static_cast<std::uint32_t>(p.flaw_strain.size()));
  }
}

template <int D>
void MpiHalo<D>::distribute(Particles<D>& p, double support, const PeriodicBox<D>& box) {
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i)
    if (p.id[i] != static_cast<std::int64_t>(i))
      throw std::logic_error("MpiHalo::distribute: particle ids must be their index in the scene's set");
  box_ = box;
  // Zoltan cuts the set; each process hands it an equal slice of the points (all hold all of them)
  // and everyone learns every particle's owner. The work is not known before the first search:
  // every particle weighs the same.
  const int ranks = comm_.size(), me = comm_.rank();
  const std::size_t lo = n * me / ranks, hi = n * (me + 1) / ranks;
  const std::vector<int> slice_owner =
      owners(*cuts_, p, lo, hi, std::vector<double>(hi - lo, 1.0), Numbering::by_geometry);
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
  std::vector<std::size_t> mine_rows;
  for (std::size_t i = 0; i < n; ++i)
    if (owner[i] == me) mine_rows.push_back(i);
  keep_rows(p, mine_rows);  // in id order
  p.ghosts = 0;
  select_ghosts(p, support);
  ghosts_after_cut_ = comm_.sum(static_cast<std::int64_t>(p.ghosts));
}

template <int D>
void MpiHalo<D>::drop_ghosts(Particles<D>& p) const {
  // After a rollback or a load the arrays may have lengths of different layouts; their first
  // `owned` entries are always the owned particles' (the owned set changes only in a cut).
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
  agree_on_fields(p);
  skin_ = skin_fraction_ * support;
  const double reach2 = (support + skin_) * (support + skin_);
  // Every process's box (empty when it owns nothing).
  Vec<D> lo = Vec<D>::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (std::size_t i = 0; i < owned; ++i) lo = lo.cwiseMin(p.x[i]), hi = hi.cwiseMax(p.x[i]);
  std::vector<std::byte> box;
  append_bytes(box, lo);
  append_bytes(box, hi);
  const auto boxes = comm_.allgather(box);
  // Send every process my particles within reach of its box, with all their values.
  send_.assign(ranks, {});
  std::vector<std::vector<std::byte>> out(ranks);
  for (int r = 0; r < ranks; ++r) {
    if (r == me) continue;
    MessageReader in(boxes[r]);
    const Vec<D> rlo = in.read<Vec<D>>(), rhi = in.read<Vec<D>>();
    for (std::size_t i = 0; i < owned; ++i)
      if (distance2_to_box(p.x[i], rlo, rhi) < reach2) {
        send_[r].push_back(static_cast<std::uint32_t>(i));
        pack(p, i, out[r]);
      }
  }
  const auto in = comm_.exchange(out);
  // The ghosts follow the owned particles, process by process, in the order they were sent.
  received_.assign(ranks, 0);
  for (int r = 0; r < ranks; ++r)
    for (MessageReader message(in[r]); !message.done(); ++received_[r], ++p.ghosts) unpack(message, p);
  reference_ = p.x;
  first_ghost_ = owned;
  ++version_;
  ++selections_;
  judge_ = true;
}

template <int D>
void MpiHalo<D>::cut(Particles<D>& p, const std::vector<double>& work) {
  const int ranks = comm_.size(), me = comm_.rank();
  const std::size_t owned = p.owned();
  const std::int64_t before = comm_.sum(static_cast<std::int64_t>(owned));
  const std::vector<int> owner = owners(*cuts_, p, 0, owned, work, Numbering::keep_points);
  // Each migrant goes with its work, for the imbalance the cut leaves.
  std::vector<std::vector<std::byte>> out(ranks);
  std::vector<std::size_t> rows;
  double work_here = 0;
  for (std::size_t i = 0; i < owned; ++i) {
    if (owner[i] == me) {
      rows.push_back(i);
      work_here += work[i];
    } else {
      pack(p, i, out[owner[i]]);
      append_bytes(out[owner[i]], work[i]);
      ++migrated_;
    }
  }
  const auto in = comm_.exchange(out);
  for (int r = 0; r < ranks; ++r)
    for (MessageReader message(in[r]); !message.done();) {
      rows.push_back(p.size());
      unpack(message, p);
      work_here += message.read<double>();
    }
  // The owned particles in id order: the layout depends on the cut alone, not on arrival order.
  std::sort(rows.begin(), rows.end(), [&](std::size_t a, std::size_t b) { return p.id[a] < p.id[b]; });
  keep_rows(p, rows);
  if (comm_.sum(static_cast<std::int64_t>(p.size())) != before)
    throw std::logic_error("MpiHalo: particles lost or duplicated in a migration");
  imbalance_after_cut_ = comm_.max(work_here) / (sum(work_here) / ranks);
  ++recuts_;
}

template <int D>
bool MpiHalo<D>::rebalance(Particles<D>& p, double support, const NeighborList<D>& pairs) {
  if (!judge_ || comm_.size() == 1) return false;
  judge_ = false;  // the same on every process: update() decides collectively
  const std::size_t owned = p.owned();
  std::vector<double> work(owned);
  double mine = 0;
  for (std::size_t i = 0; i < owned; ++i) mine += work[i] = 1.0 + pairs.neighbors(i);
  const double busiest = comm_.max(mine), mean = sum(mine) / comm_.size();
  const std::int64_t ghosts = comm_.sum(static_cast<std::int64_t>(p.ghosts));
  // Uneven beyond what the last cut could do (a few particles on many processes, or whole
  // lattice rows on one side of a plane, leave an imbalance no cut removes).
  const bool uneven = busiest > (1 + rule_.imbalance) * std::max(1.0, imbalance_after_cut_) * mean;
  const bool spread =
      static_cast<double>(ghosts) > rule_.ghost_growth * static_cast<double>(ghosts_after_cut_);
  if (!uneven && !spread) return false;
  drop_ghosts(p);
  agree_on_fields(p);
  cut(p, work);
  select_ghosts(p, support);
  judge_ = false;  // just cut
  ghosts_after_cut_ = comm_.sum(static_cast<std::int64_t>(p.ghosts));
  return true;
}

template <int D>
bool MpiHalo<D>::update(Particles<D>& p, double support) {
  const double limit2 = 0.25 * skin_ * skin_;
  bool moved = reference_.size() != p.size();
  for (std::size_t i = 0; i < p.size() && !moved; ++i)
    moved = !(box_.wrap(p.x[i] - reference_[i]).squaredNorm() <= limit2);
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
  const auto total = static_cast<std::size_t>(comm_.sum(static_cast<std::int64_t>(ids.size())));
  const auto in = comm_.exchange(
      records_by_destination(ids, values, components, comm_.size(), [](std::int64_t) { return 0; }));
  if (comm_.rank() != 0) return {};
  return values_of_records(in, components, 0, total);
}

template <int D>
Processes::IdBlock MpiHalo<D>::block_by_id(const std::vector<std::int64_t>& ids,
                                           const std::vector<double>& values, std::size_t components,
                                           std::int64_t total) const {
  const int ranks = comm_.size();
  const auto begin_of = [&](int r) { return total * r / ranks; };
  // The block an id falls in: the largest r with begin_of(r) <= id.
  const auto block_of = [&](std::int64_t id) {
    if (id < 0 || id >= total)
      throw std::logic_error(fmt::format("block_by_id: particle id {} outside [0, {})", id, total));
    int r = static_cast<int>(id * ranks / total);
    while (r + 1 < ranks && begin_of(r + 1) <= id) ++r;
    while (r > 0 && begin_of(r) > id) --r;
    return r;
  };
  Processes::IdBlock block;
  block.begin = begin_of(comm_.rank());
  block.end = begin_of(comm_.rank() + 1);
  block.values =
      values_of_records(comm_.exchange(records_by_destination(ids, values, components, ranks, block_of)),
                        components, block.begin, static_cast<std::size_t>(block.end - block.begin));
  return block;
}

template class MpiHalo<2>;
template class MpiHalo<3>;

}  // namespace sim::parallel
