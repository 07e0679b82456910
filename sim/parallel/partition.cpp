#include "sim/parallel/partition.hpp"

#include <mpi.h>
#include <zoltan.h>

#include <climits>
#include <cstring>
#include <stdexcept>
#include <string>

namespace sim::parallel {
namespace {

// Debian builds Zoltan with 32-bit ZOLTAN_ID_TYPE: a 64-bit global id is that many words.
constexpr int kGidWords = sizeof(std::int64_t) / sizeof(ZOLTAN_ID_TYPE);
static_assert(sizeof(std::int64_t) % sizeof(ZOLTAN_ID_TYPE) == 0);

struct Points {
  const std::vector<std::array<double, 3>>& xyz;
  const std::vector<std::int64_t>& ids;
  const std::vector<double>& weights;
};

int count_points(void* data, int* ierr) {
  *ierr = ZOLTAN_OK;
  return static_cast<int>(static_cast<const Points*>(data)->xyz.size());
}

void list_points(void* data, int gid_words, int lid_words, ZOLTAN_ID_PTR gids, ZOLTAN_ID_PTR lids,
                 int weight_dim, float* weights, int* ierr) {
  const auto& p = *static_cast<const Points*>(data);
  for (std::size_t i = 0; i < p.xyz.size(); ++i) {
    std::memcpy(gids + i * gid_words, &p.ids[i], sizeof(std::int64_t));
    lids[i * lid_words] = static_cast<ZOLTAN_ID_TYPE>(i);
    if (weight_dim == 1) weights[i] = static_cast<float>(p.weights[i]);  // Zoltan's weights are float
  }
  *ierr = ZOLTAN_OK;
}

int dimensions(void*, int* ierr) {
  *ierr = ZOLTAN_OK;
  return 3;
}

void coordinates(void* data, int, int lid_words, int count, ZOLTAN_ID_PTR, ZOLTAN_ID_PTR lids, int,
                 double* xyz, int* ierr) {
  const auto& p = *static_cast<const Points*>(data);
  for (int k = 0; k < count; ++k)
    for (int d = 0; d < 3; ++d) xyz[3 * k + d] = p.xyz[lids[k * lid_words]][d];
  *ierr = ZOLTAN_OK;
}

}  // namespace

// Owns the Zoltan structure so that an exception cannot leak it (or its duplicated communicator).
struct RcbCuts::Zoltan {
  Zoltan_Struct* zz;
  Zoltan() : zz(Zoltan_Create(MPI_COMM_WORLD)) {
    if (zz == nullptr) throw std::runtime_error("Zoltan_Create failed");
  }
  ~Zoltan() { Zoltan_Destroy(&zz); }
  void set(const char* name, const std::string& value) {
    if (Zoltan_Set_Param(zz, name, value.c_str()) != ZOLTAN_OK)
      throw std::runtime_error(std::string("Zoltan_Set_Param ") + name + "=" + value + " refused");
  }
};

RcbCuts::RcbCuts(const Communicator& comm) : comm_(comm) {}
RcbCuts::~RcbCuts() = default;

std::vector<int> RcbCuts::operator()(const std::vector<std::array<double, 3>>& points,
                                     const std::vector<std::int64_t>& global_ids,
                                     const std::vector<double>& weights, Numbering numbering) {
  const Communicator& comm = comm_;
  if (global_ids.size() != points.size() || weights.size() != points.size())
    throw std::invalid_argument("partition_rcb: one global id and one weight per point expected");
  if (points.size() > static_cast<std::size_t>(INT_MAX))
    throw std::length_error("partition_rcb: Zoltan counts a rank's points in an int");
  std::vector<int> owner(points.size(), comm.rank());
  if (comm.size() == 1) return owner;

  static const bool initialised = [] {
    float version = 0;
    if (Zoltan_Initialize(0, nullptr, &version) != ZOLTAN_OK)
      throw std::runtime_error("Zoltan_Initialize failed");
    return true;
  }();
  (void)initialised;

  if (!zoltan_) {
    zoltan_ = std::make_unique<Zoltan>();
    Zoltan& zoltan = *zoltan_;
    zoltan.set("DEBUG_LEVEL", "0");  // Zoltan prints timings and parameters on rank 0 otherwise
    zoltan.set("LB_METHOD", "RCB");
    zoltan.set("NUM_GID_ENTRIES", std::to_string(kGidWords));
    zoltan.set("NUM_LID_ENTRIES", "1");
    zoltan.set("OBJ_WEIGHT_DIM", "1");
    // Only the points that move (the others keep this rank). Complete lists (PARTS) made Zoltan
    // 3.83 fail with ZOLTAN_MEMERR on a rank holding no point when nothing moved (an empty list it
    // would not allocate, tests/parallel/).
    zoltan.set("RETURN_LISTS", "EXPORT");
    // Deterministic: no randomised choices; the only state carried from one cut to the next is
    // the direction of each bisection, fixed by the first (a disc turning through 45 degrees had
    // its domains flip from one axis to the other, which moved half its particles).
    zoltan.set("DETERMINISTIC", "1");
    zoltan.set("KEEP_CUTS", "1");
    zoltan.set("RCB_LOCK_DIRECTIONS", "1");
    zoltan.set("RCB_REUSE", "0");
    // Points on a cut plane all go to one side: the assignment is a function of the coordinates,
    // not of which rank held the point, and the domains are disjoint boxes.
    zoltan.set("RCB_RECTILINEAR_BLOCKS", "1");
    zoltan.set("AVERAGE_CUTS", "1");  // a cut midway between the nearest points on its two sides
  }
  Zoltan& zoltan = *zoltan_;
  // Zoltan's default (REMAP 1) renumbers the parts to keep points where they are, so the same
  // boxes came out with other rank numbers for another initial distribution (tests/parallel/).
  // Off for a first cut: the rank of each box follows from the geometry alone.
  zoltan.set("REMAP", numbering == Numbering::keep_points ? "1" : "0");

  Points data{points, global_ids, weights};
  Zoltan_Set_Num_Obj_Fn(zoltan.zz, count_points, &data);
  Zoltan_Set_Obj_List_Fn(zoltan.zz, list_points, &data);
  Zoltan_Set_Num_Geom_Fn(zoltan.zz, dimensions, &data);
  Zoltan_Set_Geom_Multi_Fn(zoltan.zz, coordinates, &data);

  int changes = 0, gid_words = 0, lid_words = 0, n_import = 0, n_export = 0;
  ZOLTAN_ID_PTR import_gids = nullptr, import_lids = nullptr, export_gids = nullptr, export_lids = nullptr;
  int *import_procs = nullptr, *import_parts = nullptr, *export_procs = nullptr, *export_parts = nullptr;
  const int status = Zoltan_LB_Partition(zoltan.zz, &changes, &gid_words, &lid_words, &n_import, &import_gids,
                                         &import_lids, &import_procs, &import_parts, &n_export, &export_gids,
                                         &export_lids, &export_procs, &export_parts);
  if (status == ZOLTAN_OK || status == ZOLTAN_WARN)
    for (int k = 0; k < n_export; ++k) owner[export_lids[k * lid_words]] = export_procs[k];
  Zoltan_LB_Free_Part(&import_gids, &import_lids, &import_procs, &import_parts);
  Zoltan_LB_Free_Part(&export_gids, &export_lids, &export_procs, &export_parts);
  if (status != ZOLTAN_OK && status != ZOLTAN_WARN)
    throw std::runtime_error("Zoltan_LB_Partition failed (code " + std::to_string(status) + ")");
  return owner;
}

std::vector<int> partition_rcb(const Communicator& comm, const std::vector<std::array<double, 3>>& points,
                               const std::vector<std::int64_t>& global_ids,
                               const std::vector<double>& weights, Numbering numbering) {
  RcbCuts cuts(comm);
  return cuts(points, global_ids, weights, numbering);
}

}  // namespace sim::parallel
