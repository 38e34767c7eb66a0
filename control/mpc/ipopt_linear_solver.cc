#include "control/mpc/ipopt_linear_solver.h"

#include <HSLLoader.h>

#include <algorithm>
#include <cstdint>
#include <list>
#include <mutex>
#include <span>

#include "control/linalg/sparse_ldlt.h"

namespace auvsim {
namespace {

using linalg::LdltFactorView;
using linalg::LdltReport;
using linalg::LdltStatus;
using linalg::PivotOrder;
using linalg::SparseLdlt;

// IW's header: a tag, the dense tail's rows, n, blocks, stored rows, where the factor starts
// in A.
constexpr int kTag = 0x4c444c54;  // "LDLT"
constexpr int kHeader = 8;
// IKEEP: the pivot order (0..n-1), the pair flags (n..2n-1), and at 2n whether it holds one.
constexpr int kOrderStored = 1;
// Patterns whose symbolic structure a thread keeps (an MPC and its GP-MPC twin, a cold start).
constexpr std::size_t kCachedPatterns = 4;

struct CachedPattern {
  int n = 0;
  std::vector<int> rows, cols;  // as Ipopt gives them, 1-based
  SparseLdlt solver;
};

thread_local std::list<CachedPattern> cache;

CachedPattern* FindOrAnalyse(int n, int nz, const int* irn, const int* icn, int* bad_entries) {
  for (auto it = cache.begin(); it != cache.end(); ++it) {
    if (it->n == n && static_cast<int>(it->rows.size()) == nz &&
        std::equal(irn, irn + nz, it->rows.begin()) &&
        std::equal(icn, icn + nz, it->cols.begin())) {
      cache.splice(cache.begin(), cache, it);
      return &cache.front();
    }
  }
  linalg::SymmetricPattern pattern;
  pattern.n = n;
  pattern.rows.resize(nz);
  pattern.cols.resize(nz);
  for (int t = 0; t < nz; ++t) {
    pattern.rows[t] = irn[t] - 1;
    pattern.cols[t] = icn[t] - 1;
  }
  CachedPattern entry;
  if (entry.solver.Analyse(pattern, bad_entries) != LdltStatus::kOk) return nullptr;
  entry.n = n;
  entry.rows.assign(irn, irn + nz);
  entry.cols.assign(icn, icn + nz);
  cache.push_front(std::move(entry));
  if (cache.size() > kCachedPatterns) cache.pop_back();
  return &cache.front();
}

// The cached pattern of MA27AD's and MA27BD's arguments, or null with INFO(1) (and INFO(2))
// set as MA27 reports bad arguments: -1 for N < 1, -2 for NZ < 0, 1 for out-of-range entries.
CachedPattern* PatternOfArguments(int n, int nz, const int* irn, const int* icn, int* info) {
  if (n < 1 || nz < 0) {
    info[0] = n < 1 ? -1 : -2;
    return nullptr;
  }
  int bad = 0;
  CachedPattern* entry = FindOrAnalyse(n, nz, irn, icn, &bad);
  if (entry == nullptr) {
    info[0] = 1;
    info[1] = bad;
  }
  return entry;
}

bool SameOrder(const PivotOrder& order, const int* ikeep, int n) {
  if (static_cast<int>(order.perm.size()) != n) return false;
  for (int k = 0; k < n; ++k) {
    if (order.perm[k] != ikeep[k] || order.pairs_with_next[k] != ikeep[n + k]) return false;
  }
  return true;
}

void StoreOrder(const PivotOrder& order, int* ikeep, int n) {
  for (int k = 0; k < n; ++k) {
    ikeep[k] = order.perm[k];
    ikeep[n + k] = order.pairs_with_next[k];
  }
  ikeep[2 * n] = kOrderStored;
}

// MA27ID: defaults. Only CNTL(1), the pivot tolerance, is read (by MA27BD).
void Ma27Id(int* icntl, double* cntl) {
  std::fill(icntl, icntl + 30, 0);
  std::fill(cntl, cntl + 5, 0.0);
  cntl[0] = 0.1;
}

// MA27AD: checks the pattern, estimates the factor's size (INFO(5) reals, INFO(6) integers)
// and marks IKEEP as holding no order yet: the first MA27BD chooses it from the values.
void Ma27Ad(int* n, int* nz, const int* irn, const int* icn, int* /*iw*/, int* /*liw*/, int* ikeep,
            int* /*iw1*/, int* nsteps, int* /*iflag*/, int* /*icntl*/, double* /*cntl*/, int* info,
            double* ops) {
  std::fill(info, info + 20, 0);
  *ops = 0.0;
  *nsteps = 1;
  CachedPattern* entry = PatternOfArguments(*n, *nz, irn, icn, info);
  if (entry == nullptr) return;
  SparseLdlt& solver = entry->solver;
  const std::vector<double> unit(*nz, 1.0);
  solver.SetOrder(solver.ChooseOrder(unit));
  info[4] = static_cast<int>(*nz + solver.factor_doubles());
  info[5] = static_cast<int>(kHeader + solver.factor_ints());
  solver.ResetOrder();
  std::fill(ikeep, ikeep + 3 * *n, 0);
}

// MA27BD: factors the values in A(1..NZ) and stores the factor after them and in IW.
void Ma27Bd(int* n, int* nz, const int* irn, const int* icn, double* a, int* la, int* iw, int* liw,
            int* ikeep, int* /*nsteps*/, int* maxfrt, int* /*iw1*/, int* /*icntl*/, double* cntl,
            int* info) {
  std::fill(info, info + 20, 0);
  *maxfrt = *n;  // MA27CD's W: the solve's work vector
  CachedPattern* entry = PatternOfArguments(*n, *nz, irn, icn, info);
  if (entry == nullptr) return;
  SparseLdlt& solver = entry->solver;
  if (ikeep[2 * *n] != kOrderStored) {
    solver.ResetOrder();
  } else if (!SameOrder(solver.order(), ikeep, *n)) {
    PivotOrder stored;
    stored.perm.assign(ikeep, ikeep + *n);
    stored.pairs_with_next.assign(ikeep + *n, ikeep + 2 * *n);
    if (!solver.SetOrder(stored)) solver.ResetOrder();
  }
  const LdltReport report = solver.Factorize(std::span<const double>(a, *nz), cntl[0]);
  if (solver.has_order()) StoreOrder(solver.order(), ikeep, *n);
  if (report.status != LdltStatus::kOk) {
    info[0] = 3;  // singular: Ipopt regularizes
    info[1] = report.rank;
    return;
  }
  const std::int64_t ints = kHeader + solver.factor_ints();
  const std::int64_t reals = *nz + solver.factor_doubles();
  if (ints > *liw) {
    info[0] = -3;
    info[1] = static_cast<int>(ints);
    return;
  }
  if (reals > *la) {
    info[0] = -4;
    info[1] = static_cast<int>(reals);
    return;
  }
  info[14] = report.negative_eigenvalues;
  const LdltFactorView v = solver.View();
  iw[0] = kTag;
  iw[1] = v.tail;
  iw[2] = *n;
  iw[3] = v.blocks;
  iw[4] = v.row_ptr[v.blocks];
  iw[5] = *nz;
  int* out = iw + kHeader;
  out = std::copy(v.perm, v.perm + v.n, out);
  out = std::copy(v.block_first, v.block_first + v.blocks + 1, out);
  out = std::copy(v.row_ptr, v.row_ptr + v.blocks + 1, out);
  out = std::copy(v.value_ptr, v.value_ptr + v.blocks + 1, out);
  out = std::copy(v.rows, v.rows + v.row_ptr[v.blocks], out);
  std::copy(v.tail_pivots, v.tail_pivots + v.tail, out);
  double* factor = a + *nz;
  factor = std::copy(v.values, v.values + v.value_ptr[v.blocks], factor);
  factor = std::copy(v.d_inverse, v.d_inverse + 3 * v.blocks, factor);
  std::copy(v.tail_factor, v.tail_factor + static_cast<std::size_t>(v.tail) * v.tail, factor);
}

// MA27CD: solves with the factor MA27BD stored, in place on RHS.
void Ma27Cd(int* n, double* a, int* /*la*/, int* iw, int* /*liw*/, double* w, int* /*maxfrt*/,
            double* rhs, int* /*iw1*/, int* /*nsteps*/, int* /*icntl*/, double* /*cntl*/) {
  if (iw[0] != kTag || iw[2] != *n) return;  // no factor: Ipopt never solves without one
  const double* factor = a + iw[5];
  LdltFactorView v;
  v.n = *n;
  v.blocks = iw[3];
  v.perm = iw + kHeader;
  v.block_first = v.perm + v.n;
  v.row_ptr = v.block_first + v.blocks + 1;
  v.value_ptr = v.row_ptr + v.blocks + 1;
  v.rows = v.value_ptr + v.blocks + 1;
  v.values = factor;
  v.d_inverse = factor + v.value_ptr[v.blocks];
  v.tail = iw[1];
  v.tail_pivots = v.rows + v.row_ptr[v.blocks];
  v.tail_factor = v.d_inverse + 3 * v.blocks;
  linalg::SolveWithFactor(v, rhs, w);
}

}  // namespace

void RegisterLdltWithIpopt() {
  static std::once_flag once;
  std::call_once(once, [] { LSL_setMA27(Ma27Ad, Ma27Bd, Ma27Cd, Ma27Id); });
}

void UseLdltLinearSolver(Ipopt::OptionsList& options) {
  RegisterLdltWithIpopt();
  options.SetStringValue("linear_solver", "ma27");
  // Debian's Ipopt has no MC19; the MPC's KKT systems need no scaling of their own (Ipopt's
  // NLP scaling applies).
  options.SetStringValue("linear_system_scaling", "none");
  // A dense tail needs up to n^2 reals: grow the workspace by what is asked, not tenfold.
  options.SetNumericValue("ma27_meminc_factor", 1.2);
}

}  // namespace auvsim
