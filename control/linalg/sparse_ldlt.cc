#include "control/linalg/sparse_ldlt.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>

extern "C" {
// LAPACK (linked with Ipopt); the trailing arguments are gfortran's hidden string lengths.
void dsytrf_(const char* uplo, const int* n, double* a, const int* lda, int* ipiv, double* work,
             const int* lwork, int* info, std::size_t uplo_length);
void dsytrs_(const char* uplo, const int* n, const int* nrhs, const double* a, const int* lda,
             const int* ipiv, double* b, const int* ldb, int* info, std::size_t uplo_length);
}

namespace auvsim::linalg {
namespace {

// A diagonal this small next to its row's largest entry marks a row (a KKT constraint row)
// that needs a 2x2 pivot with a coupled column.
constexpr double kSmallDiagonal = 1e-3;
// A pivot is numerically zero below this fraction of its rows' largest entries (a 2x2 pivot:
// its determinant below it times the product of both rows' largest entries).
constexpr double kZeroPivot = 1e-13;
// Reorders tried after a failed pivot before the rows from it on are factored densely.
constexpr int kReorderAttempts = 2;
// A failed pivot with at most this many rows from it to the end: those rows' Schur complement
// is factored densely at once, which costs less than a new order (a few tens of microseconds).
constexpr int kDenseTailRows = 64;

struct TwoByTwo {
  double d11, d21, d22;
  double Determinant() const { return d11 * d22 - d21 * d21; }
  int NegativeEigenvalues() const {
    const double det = Determinant();
    if (det < 0.0) return 1;
    return d11 + d22 < 0.0 ? 2 : 0;
  }
};

// Minimum degree on a graph of weighted nodes, with bitset adjacency (small graphs only).
class MinimumDegree {
 public:
  // `weight`: 1 or 2, the rows a node stands for.
  MinimumDegree(int nodes, const std::vector<int>& weight)
      : nodes_(nodes),
        words_((nodes + 63) / 64),
        adjacency_(static_cast<std::size_t>(nodes) * words_, 0),
        heavy_(words_, 0) {
    for (int v = 0; v < nodes_; ++v) {
      if (weight[v] > 1) heavy_[v / 64] |= Bit(v);
    }
  }
  void Connect(int a, int b) {
    if (a == b) return;
    Row(a)[b / 64] |= Bit(b);
    Row(b)[a / 64] |= Bit(a);
  }
  // The elimination order; nodes with `last` set only after all others. Ties go to the lower
  // index, which keeps a banded (stage-ordered) structure in its natural order.
  std::vector<int> Order(const std::vector<std::uint8_t>& last) {
    std::vector<int> degree(nodes_);
    for (int v = 0; v < nodes_; ++v) degree[v] = Degree(v);
    std::vector<std::uint8_t> alive(nodes_, 1);
    std::vector<int> order;
    order.reserve(nodes_);
    std::vector<int> neighbours;
    for (int step = 0; step < nodes_; ++step) {
      int best = -1;
      long best_key = std::numeric_limits<long>::max();
      for (int v = 0; v < nodes_; ++v) {
        if (!alive[v]) continue;
        const long key = degree[v] + (last[v] ? 1L << 40 : 0L);
        if (key < best_key) {
          best_key = key;
          best = v;
        }
      }
      order.push_back(best);
      alive[best] = 0;
      std::uint64_t* eliminated = Row(best);
      neighbours.clear();
      for (int w = 0; w < words_; ++w) {
        for (std::uint64_t bits = eliminated[w]; bits != 0; bits &= bits - 1) {
          neighbours.push_back(w * 64 + std::countr_zero(bits));
        }
      }
      // The eliminated node's neighbours become a clique.
      for (int u : neighbours) {
        std::uint64_t* row = Row(u);
        for (int w = 0; w < words_; ++w) row[w] |= eliminated[w];
        row[u / 64] &= ~Bit(u);
        row[best / 64] &= ~Bit(best);
        degree[u] = Degree(u);
      }
    }
    return order;
  }

 private:
  static std::uint64_t Bit(int v) { return std::uint64_t{1} << (v % 64); }
  std::uint64_t* Row(int v) { return adjacency_.data() + static_cast<std::size_t>(v) * words_; }
  int Degree(int v) {
    const std::uint64_t* row = Row(v);
    int d = 0;
    for (int w = 0; w < words_; ++w) {
      d += std::popcount(row[w]) + std::popcount(row[w] & heavy_[w]);
    }
    return d;
  }

  int nodes_, words_;
  std::vector<std::uint64_t> adjacency_, heavy_;
};

}  // namespace

void SolveWithFactor(const LdltFactorView& f, double* rhs, double* work) {
  for (int k = 0; k < f.n; ++k) work[k] = rhs[f.perm[k]];
  for (int b = 0; b < f.blocks; ++b) {
    const int first = f.block_first[b], size = f.block_first[b + 1] - first;
    const int begin = f.row_ptr[b], m = f.row_ptr[b + 1] - begin;
    const int* rows = f.rows + begin;
    for (int c = 0; c < size; ++c) {
      const double x = work[first + c];
      if (x == 0.0) continue;
      const double* l = f.values + f.value_ptr[b] + c * m;
      for (int q = 0; q < m; ++q) work[rows[q]] -= l[q] * x;
    }
  }
  for (int b = 0; b < f.blocks; ++b) {
    const int first = f.block_first[b];
    const double* inv = f.d_inverse + 3 * b;
    if (f.block_first[b + 1] - first == 1) {
      work[first] *= inv[0];
    } else {
      const double x0 = work[first], x1 = work[first + 1];
      work[first] = inv[0] * x0 + inv[1] * x1;
      work[first + 1] = inv[1] * x0 + inv[2] * x1;
    }
  }
  if (f.tail > 0) {
    const int one = 1;
    int info = 0;
    dsytrs_("L", &f.tail, &one, f.tail_factor, &f.tail, f.tail_pivots, work + f.n - f.tail, &f.tail,
            &info, 1);
  }
  for (int b = f.blocks - 1; b >= 0; --b) {
    const int first = f.block_first[b], size = f.block_first[b + 1] - first;
    const int begin = f.row_ptr[b], m = f.row_ptr[b + 1] - begin;
    const int* rows = f.rows + begin;
    for (int c = 0; c < size; ++c) {
      const double* l = f.values + f.value_ptr[b] + c * m;
      double sum = 0.0;
      for (int q = 0; q < m; ++q) sum += l[q] * work[rows[q]];
      work[first + c] -= sum;
    }
  }
  for (int k = 0; k < f.n; ++k) rhs[f.perm[k]] = work[k];
}

LdltStatus SparseLdlt::Analyse(const SymmetricPattern& pattern, int* bad_entries) {
  n_ = 0;
  entry_row_.clear();
  entry_col_.clear();
  entry_of_triplet_.clear();
  order_ = {};
  int bad = 0;
  if (pattern.rows.size() != pattern.cols.size()) bad = -1;
  for (std::size_t t = 0; bad >= 0 && t < pattern.rows.size(); ++t) {
    const int r = pattern.rows[t], c = pattern.cols[t];
    if (r < 0 || r >= pattern.n || c < 0 || c >= pattern.n) ++bad;
  }
  if (bad_entries != nullptr) *bad_entries = std::max(bad, 0);
  if (pattern.n < 1 || bad != 0) return LdltStatus::kBadPattern;
  n_ = pattern.n;
  const std::size_t count = pattern.rows.size();
  std::vector<std::pair<std::int64_t, int>> keyed(count);
  for (std::size_t t = 0; t < count; ++t) {
    const int hi = std::max(pattern.rows[t], pattern.cols[t]);
    const int lo = std::min(pattern.rows[t], pattern.cols[t]);
    keyed[t] = {static_cast<std::int64_t>(hi) * n_ + lo, static_cast<int>(t)};
  }
  std::sort(keyed.begin(), keyed.end());
  entry_of_triplet_.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    if (i == 0 || keyed[i].first != keyed[i - 1].first) {
      entry_row_.push_back(static_cast<int>(keyed[i].first / n_));
      entry_col_.push_back(static_cast<int>(keyed[i].first % n_));
    }
    entry_of_triplet_[keyed[i].second] = static_cast<int>(entry_row_.size()) - 1;
  }
  return LdltStatus::kOk;
}

PivotOrder SparseLdlt::ChooseOrder(std::span<const double> values,
                                   std::span<const int> delayed) const {
  const int entries = static_cast<int>(entry_row_.size());
  std::vector<double> entry_value(entries, 0.0);
  for (std::size_t t = 0; t < entry_of_triplet_.size(); ++t) {
    entry_value[entry_of_triplet_[t]] += values[t];
  }
  std::vector<double> diagonal(n_, 0.0), off_max(n_, 0.0);
  std::vector<int> degree(n_, 0);
  for (int e = 0; e < entries; ++e) {
    const int r = entry_row_[e], c = entry_col_[e];
    const double a = std::abs(entry_value[e]);
    if (r == c) {
      diagonal[r] = a;
    } else {
      off_max[r] = std::max(off_max[r], a);
      off_max[c] = std::max(off_max[c], a);
      ++degree[r];
      ++degree[c];
    }
  }
  // Symmetric adjacency with values, for pairing.
  std::vector<int> start(n_ + 1, 0);
  for (int v = 0; v < n_; ++v) start[v + 1] = start[v] + degree[v];
  std::vector<int> fill(start.begin(), start.end() - 1), neighbour(start[n_]);
  std::vector<double> weight(start[n_]);
  for (int e = 0; e < entries; ++e) {
    const int r = entry_row_[e], c = entry_col_[e];
    if (r == c) continue;
    neighbour[fill[r]] = c;
    weight[fill[r]++] = std::abs(entry_value[e]);
    neighbour[fill[c]] = r;
    weight[fill[c]++] = std::abs(entry_value[e]);
  }
  std::vector<std::uint8_t> is_delayed(n_, 0);
  for (int v : delayed) is_delayed[v] = 1;
  auto negligible = [&](int v) { return diagonal[v] <= kSmallDiagonal * off_max[v]; };
  // A negligible-diagonal row z pairs with the neighbour v giving the stablest 2x2 pivot
  // [[d_v, a], [a, ~0]]: its inverse [[0, 1/a], [1/a, -d_v/a^2]] grows z's column of L by up
  // to (a off_max_v + d_v off_max_z) / a^2 (Duff-Reid's bound on the matrix's values); the
  // smallest growth wins, which keeps away from variables whose barrier diagonal grows during
  // a solve. The largest coupling alone chose such variables, whose pivots then failed: on
  // paper/track_sinusoid 31 s of run against 12 s; also bounding v's column (off_max_z / a),
  // or the largest coupling within 10x of the least growth, took 57 and 70 s.
  std::vector<int> partner(n_, -1);
  for (int z = 0; z < n_; ++z) {
    if (partner[z] >= 0 || !negligible(z)) continue;
    int best = -1;
    double best_score = 0.0;
    for (int i = start[z]; i < start[z + 1]; ++i) {
      const int v = neighbour[i];
      if (partner[v] >= 0 || is_delayed[v] != is_delayed[z] || weight[i] == 0.0) continue;
      const double a = weight[i];
      const double score = a * a / (a * off_max[v] + diagonal[v] * off_max[z]);
      if (score > best_score) {
        best_score = score;
        best = v;
      }
    }
    if (best >= 0) {
      partner[z] = best;
      partner[best] = z;
    }
  }
  // Blocks numbered by their lowest member, so ties in the ordering keep the natural order.
  std::vector<int> block_of(n_, -1), first_member, second_member;
  for (int v = 0; v < n_; ++v) {
    if (block_of[v] >= 0) continue;
    block_of[v] = static_cast<int>(first_member.size());
    first_member.push_back(v);
    second_member.push_back(partner[v]);
    if (partner[v] >= 0) block_of[partner[v]] = block_of[v];
  }
  const int blocks = static_cast<int>(first_member.size());
  std::vector<int> block_weight(blocks);
  std::vector<std::uint8_t> block_last(blocks);
  for (int b = 0; b < blocks; ++b) {
    block_weight[b] = second_member[b] >= 0 ? 2 : 1;
    // A negligible diagonal left without a partner fails as a 1x1 pivot unless fill makes it
    // nonzero: last, with the delayed rows, where the dense tail takes it if it still fails.
    const bool unpaired = second_member[b] < 0 && negligible(first_member[b]);
    block_last[b] = is_delayed[first_member[b]] || unpaired;
  }
  MinimumDegree graph(blocks, block_weight);
  for (int e = 0; e < entries; ++e) graph.Connect(block_of[entry_row_[e]], block_of[entry_col_[e]]);
  PivotOrder order;
  order.perm.reserve(n_);
  order.pairs_with_next.assign(n_, 0);
  for (int b : graph.Order(block_last)) {
    order.perm.push_back(first_member[b]);
    if (second_member[b] >= 0) {
      order.pairs_with_next[order.perm.size() - 1] = 1;
      order.perm.push_back(second_member[b]);
    }
  }
  return order;
}

bool SparseLdlt::SetOrder(const PivotOrder& order) {
  if (static_cast<int>(order.perm.size()) != n_ ||
      static_cast<int>(order.pairs_with_next.size()) != n_) {
    return false;
  }
  std::vector<std::uint8_t> seen(n_, 0);
  for (int k = 0; k < n_; ++k) {
    const int v = order.perm[k];
    if (v < 0 || v >= n_ || seen[v]) return false;
    seen[v] = 1;
    if (order.pairs_with_next[k] != 0) {
      if (k + 1 >= n_ || order.pairs_with_next[k + 1] != 0) return false;
      ++k;
      const int w = order.perm[k];
      if (w < 0 || w >= n_ || seen[w]) return false;
      seen[w] = 1;
    }
  }
  order_ = order;
  BuildSymbolic();
  return true;
}

void SparseLdlt::BuildSymbolic() {
  const std::vector<int>& perm = order_.perm;
  std::vector<int> position(n_);
  for (int k = 0; k < n_; ++k) position[perm[k]] = k;
  block_first_.clear();
  block_of_.assign(n_, 0);
  for (int k = 0; k < n_; ++k) {
    block_first_.push_back(k);
    block_of_[k] = static_cast<int>(block_first_.size()) - 1;
    if (order_.pairs_with_next[k] != 0) {
      block_of_[k + 1] = block_of_[k];
      ++k;
    }
  }
  const int blocks = static_cast<int>(block_first_.size());
  block_first_.push_back(n_);
  // Block pattern: for each block row, its earlier block columns.
  const int entries = static_cast<int>(entry_row_.size());
  std::vector<int> lower_start(blocks + 1, 0);
  for (int e = 0; e < entries; ++e) {
    const int a = block_of_[position[entry_row_[e]]], b = block_of_[position[entry_col_[e]]];
    if (a != b) ++lower_start[std::max(a, b) + 1];
  }
  for (int b = 0; b < blocks; ++b) lower_start[b + 1] += lower_start[b];
  std::vector<int> lower(lower_start[blocks]), cursor(lower_start.begin(), lower_start.end() - 1);
  for (int e = 0; e < entries; ++e) {
    const int a = block_of_[position[entry_row_[e]]], b = block_of_[position[entry_col_[e]]];
    if (a != b) lower[cursor[std::max(a, b)]++] = std::min(a, b);
  }
  // Elimination tree and column patterns (row subtrees, Liu), counted, then filled.
  std::vector<int> parent(blocks, -1), flag(blocks, -1), scalar_rows(blocks, 0);
  auto size_of = [&](int b) { return block_first_[b + 1] - block_first_[b]; };
  for (int k = 0; k < blocks; ++k) {
    flag[k] = k;
    for (int i = lower_start[k]; i < lower_start[k + 1]; ++i) {
      for (int j = lower[i]; flag[j] != k; j = parent[j]) {
        if (parent[j] < 0) parent[j] = k;
        scalar_rows[j] += size_of(k);
        flag[j] = k;
      }
    }
  }
  row_ptr_.assign(blocks + 1, 0);
  value_ptr_.assign(blocks + 1, 0);
  for (int b = 0; b < blocks; ++b) {
    row_ptr_[b + 1] = row_ptr_[b] + scalar_rows[b];
    value_ptr_[b + 1] = value_ptr_[b] + scalar_rows[b] * size_of(b);
  }
  rows_.resize(row_ptr_[blocks]);
  std::vector<int> next(row_ptr_.begin(), row_ptr_.end() - 1);
  std::fill(flag.begin(), flag.end(), -1);
  std::vector<int> update_count(blocks, 0);
  for (int k = 0; k < blocks; ++k) {
    flag[k] = k;
    for (int i = lower_start[k]; i < lower_start[k + 1]; ++i) {
      for (int j = lower[i]; flag[j] != k; j = parent[j]) {
        for (int s = block_first_[k]; s < block_first_[k + 1]; ++s) rows_[next[j]++] = s;
        ++update_count[k];
        flag[j] = k;
      }
    }
  }
  // Left-looking updates: block J receives from each column K holding rows of J.
  update_ptr_.assign(blocks + 1, 0);
  for (int b = 0; b < blocks; ++b) update_ptr_[b + 1] = update_ptr_[b] + update_count[b];
  update_block_.resize(update_ptr_[blocks]);
  update_pos_.resize(update_ptr_[blocks]);
  std::vector<int> slot(update_ptr_.begin(), update_ptr_.end() - 1);
  for (int k = 0; k < blocks; ++k) {
    for (int p = row_ptr_[k]; p < row_ptr_[k + 1]; p += size_of(block_of_[rows_[p]])) {
      const int j = block_of_[rows_[p]];
      update_block_[slot[j]] = k;
      update_pos_[slot[j]++] = p - row_ptr_[k];
    }
  }
  entry_slot_.resize(entries);
  for (int e = 0; e < entries; ++e) {
    const int hi = std::max(position[entry_row_[e]], position[entry_col_[e]]);
    const int lo = std::min(position[entry_row_[e]], position[entry_col_[e]]);
    const int b = block_of_[lo], local_col = lo - block_first_[b];
    if (block_of_[hi] == b) {
      const int local_row = hi - block_first_[b];
      entry_slot_[e] = -1 - (3 * b + local_row + local_col);
    } else {
      const int* begin = rows_.data() + row_ptr_[b];
      const int* end = rows_.data() + row_ptr_[b + 1];
      const int p = static_cast<int>(std::lower_bound(begin, end, hi) - begin);
      entry_slot_[e] = value_ptr_[b] + local_col * (row_ptr_[b + 1] - row_ptr_[b]) + p;
    }
  }
  values_.assign(value_ptr_[blocks], 0.0);
  d_.assign(3 * blocks, 0.0);
  d_inverse_.assign(3 * blocks, 0.0);
  work0_.assign(n_, 0.0);
  work1_.assign(n_, 0.0);
  tail_factor_.clear();
  tail_pivots_.clear();
}

int SparseLdlt::NumericFactor(std::span<const double> values, double u, int* negative) {
  std::fill(values_.begin(), values_.end(), 0.0);
  std::fill(d_.begin(), d_.end(), 0.0);
  for (std::size_t t = 0; t < entry_of_triplet_.size(); ++t) {
    const int slot = entry_slot_[entry_of_triplet_[t]];
    if (slot >= 0) {
      values_[slot] += values[t];
    } else {
      d_[-1 - slot] += values[t];
    }
  }
  const int blocks = static_cast<int>(block_first_.size()) - 1;
  *negative = 0;
  for (int j = 0; j < blocks; ++j) {
    AccumulateBlock(j, j);
    if (!EliminateBlock(j, u, negative)) return j;
  }
  return -1;
}

void SparseLdlt::AccumulateBlock(int j, int eliminated) {
  double* w0 = work0_.data();
  double* w1 = work1_.data();
  const int first = block_first_[j], size = block_first_[j + 1] - first;
  const int m = row_ptr_[j + 1] - row_ptr_[j];
  const int* rows = rows_.data() + row_ptr_[j];
  const double* l = values_.data() + value_ptr_[j];
  const double* d = d_.data() + 3 * j;
  w0[first] = d[0];
  if (size == 2) {
    w0[first + 1] = d[1];
    w1[first + 1] = d[2];
  }
  for (int q = 0; q < m; ++q) w0[rows[q]] = l[q];
  if (size == 2) {
    for (int q = 0; q < m; ++q) w1[rows[q]] = l[m + q];
  }
  // The update list is in ascending block order.
  for (int i = update_ptr_[j]; i < update_ptr_[j + 1] && update_block_[i] < eliminated; ++i) {
    const int k = update_block_[i], p = update_pos_[i];
    const int size_k = block_first_[k + 1] - block_first_[k];
    const int mk = row_ptr_[k + 1] - row_ptr_[k];
    const int* rows_k = rows_.data() + row_ptr_[k];
    const double* lk = values_.data() + value_ptr_[k];
    const double* dk = d_.data() + 3 * k;
    // y[c] = (row first+c of L_K) * D_K.
    double y[2][2] = {{0, 0}, {0, 0}};
    for (int c = 0; c < size; ++c) {
      if (size_k == 1) {
        y[c][0] = lk[p + c] * dk[0];
      } else {
        const double a = lk[p + c], b = lk[mk + p + c];
        y[c][0] = a * dk[0] + b * dk[1];
        y[c][1] = a * dk[1] + b * dk[2];
      }
    }
    double* targets[2] = {w0, w1};
    for (int c = 0; c < size; ++c) {
      double* w = targets[c];
      if (size_k == 1) {
        const double y0 = y[c][0];
        for (int q = p; q < mk; ++q) w[rows_k[q]] -= lk[q] * y0;
      } else {
        const double y0 = y[c][0], y1 = y[c][1];
        const double* lk1 = lk + mk;
        for (int q = p; q < mk; ++q) w[rows_k[q]] -= lk[q] * y0 + lk1[q] * y1;
      }
    }
  }
}

void SparseLdlt::ClearBlock(int j) {
  const int first = block_first_[j], size = block_first_[j + 1] - first;
  work0_[first] = 0.0;
  if (size == 2) work0_[first + 1] = work1_[first] = work1_[first + 1] = 0.0;
  for (int p = row_ptr_[j]; p < row_ptr_[j + 1]; ++p) work0_[rows_[p]] = work1_[rows_[p]] = 0.0;
}

bool SparseLdlt::EliminateBlock(int j, double u, int* negative) {
  const double* w0 = work0_.data();
  const double* w1 = work1_.data();
  const int first = block_first_[j], size = block_first_[j + 1] - first;
  const int m = row_ptr_[j + 1] - row_ptr_[j];
  const int* rows = rows_.data() + row_ptr_[j];
  double* l = values_.data() + value_ptr_[j];
  double* d = d_.data() + 3 * j;
  double column_max0 = 0.0, column_max1 = 0.0;
  for (int q = 0; q < m; ++q) column_max0 = std::max(column_max0, std::abs(w0[rows[q]]));
  if (size == 2) {
    for (int q = 0; q < m; ++q) column_max1 = std::max(column_max1, std::abs(w1[rows[q]]));
  }
  double* inverse = d_inverse_.data() + 3 * j;
  if (size == 1) {
    const double pivot = w0[first];
    const double zero = kZeroPivot * row_scale_[order_.perm[first]];
    if (!(std::abs(pivot) > zero && std::abs(pivot) >= u * column_max0)) {
      ClearBlock(j);
      return false;
    }
    d[0] = pivot;
    inverse[0] = 1.0 / pivot;
    for (int q = 0; q < m; ++q) l[q] = w0[rows[q]] * inverse[0];
    if (pivot < 0.0) ++*negative;
  } else {
    const TwoByTwo pivot{w0[first], w0[first + 1], w1[first + 1]};
    const double det = pivot.Determinant();
    // Duff-Reid: |D^{-1}| (column maxima) <= 1/u, with |D^{-1}| = |adj D| / |det|.
    const double zero =
        kZeroPivot * row_scale_[order_.perm[first]] * row_scale_[order_.perm[first + 1]];
    const bool stable =
        std::abs(det) > zero &&
        u * (std::abs(pivot.d22) * column_max0 + std::abs(pivot.d21) * column_max1) <=
            std::abs(det) &&
        u * (std::abs(pivot.d21) * column_max0 + std::abs(pivot.d11) * column_max1) <=
            std::abs(det);
    if (!stable) {
      ClearBlock(j);
      return false;
    }
    d[0] = pivot.d11;
    d[1] = pivot.d21;
    d[2] = pivot.d22;
    inverse[0] = pivot.d22 / det;
    inverse[1] = -pivot.d21 / det;
    inverse[2] = pivot.d11 / det;
    for (int q = 0; q < m; ++q) {
      const double x0 = w0[rows[q]], x1 = w1[rows[q]];
      l[q] = x0 * inverse[0] + x1 * inverse[1];
      l[m + q] = x0 * inverse[1] + x1 * inverse[2];
    }
    *negative += pivot.NegativeEigenvalues();
  }
  ClearBlock(j);
  return true;
}

int SparseLdlt::FactorTail(int first_block, int* negative) {
  const int blocks = static_cast<int>(block_first_.size()) - 1;
  const int tail_first = block_first_[first_block], t = n_ - tail_first;
  tail_factor_.assign(static_cast<std::size_t>(t) * t, 0.0);
  tail_pivots_.assign(t, 0);
  auto at = [&](int r, int c) -> double& {
    return tail_factor_[static_cast<std::size_t>(c - tail_first) * t + (r - tail_first)];
  };
  for (int j = first_block; j < blocks; ++j) {
    AccumulateBlock(j, first_block);
    const int first = block_first_[j], size = block_first_[j + 1] - first;
    const double* columns[2] = {work0_.data(), work1_.data()};
    for (int c = 0; c < size; ++c) {
      for (int r = first + c; r < first + size; ++r) at(r, first + c) = columns[c][r];
      for (int p = row_ptr_[j]; p < row_ptr_[j + 1]; ++p) {
        at(rows_[p], first + c) = columns[c][rows_[p]];
      }
    }
    ClearBlock(j);
  }
  int info = 0, lwork = -1;
  double optimal = 0.0;
  dsytrf_("L", &t, tail_factor_.data(), &t, tail_pivots_.data(), &optimal, &lwork, &info, 1);
  lwork = std::max(1, static_cast<int>(optimal));
  std::vector<double> work(lwork);
  dsytrf_("L", &t, tail_factor_.data(), &t, tail_pivots_.data(), work.data(), &lwork, &info, 1);
  // The original row at each tail position, following dsytrf's interchanges.
  std::vector<int> row(order_.perm.begin() + tail_first, order_.perm.end());
  int rank = 0;
  *negative = 0;
  for (int k = 0; k < t; ++k) {
    const double* column = tail_factor_.data() + static_cast<std::size_t>(k) * t;
    if (tail_pivots_[k] > 0) {
      std::swap(row[k], row[tail_pivots_[k] - 1]);
      const double pivot = column[k];
      if (std::abs(pivot) > kZeroPivot * row_scale_[row[k]]) {
        ++rank;
        if (pivot < 0.0) ++*negative;
      }
    } else {
      std::swap(row[k + 1], row[-tail_pivots_[k] - 1]);
      const TwoByTwo pivot{column[k], column[k + 1], column[t + k + 1]};
      const bool regular =
          std::abs(pivot.Determinant()) > kZeroPivot * row_scale_[row[k]] * row_scale_[row[k + 1]];
      rank += regular ? 2 : 1;
      if (regular) *negative += pivot.NegativeEigenvalues();
      ++k;
    }
  }
  return rank;  // dsytrf's INFO > 0, an exactly zero pivot, is among the rank's zeros
}

LdltReport SparseLdlt::Factorize(std::span<const double> values, double pivot_tolerance) {
  LdltReport report;
  if (n_ < 1 || values.size() != entry_of_triplet_.size()) {
    report.status = LdltStatus::kBadPattern;
    return report;
  }
  // Each row's largest entry, the scale of its pivot's zero test.
  std::vector<double> entry_value(entry_row_.size(), 0.0);
  for (std::size_t t = 0; t < entry_of_triplet_.size(); ++t) {
    entry_value[entry_of_triplet_[t]] += values[t];
  }
  row_scale_.assign(n_, 0.0);
  for (std::size_t e = 0; e < entry_value.size(); ++e) {
    const double a = std::abs(entry_value[e]);
    row_scale_[entry_row_[e]] = std::max(row_scale_[entry_row_[e]], a);
    row_scale_[entry_col_[e]] = std::max(row_scale_[entry_col_[e]], a);
  }
  if (!has_order()) {
    order_ = ChooseOrder(values);
    BuildSymbolic();
  }
  int negative = 0;
  int failed = NumericFactor(values, pivot_tolerance, &negative);
  std::vector<int> delayed;
  for (int attempt = 0;
       failed >= 0 && attempt < kReorderAttempts && n_ - block_first_[failed] > kDenseTailRows;
       ++attempt) {
    for (int k = block_first_[failed]; k < block_first_[failed + 1]; ++k) {
      delayed.push_back(order_.perm[k]);
    }
    order_ = ChooseOrder(values, delayed);
    BuildSymbolic();
    report.reordered = true;
    failed = NumericFactor(values, pivot_tolerance, &negative);
  }
  report.negative_eigenvalues = negative;
  report.rank = n_;
  tail_factor_.clear();
  tail_pivots_.clear();
  if (failed >= 0) {
    int tail_negative = 0;
    const int tail_rank = FactorTail(failed, &tail_negative);
    report.dense_tail = n_ - block_first_[failed];
    report.rank = n_ - report.dense_tail + tail_rank;
    report.negative_eigenvalues += tail_negative;
    if (report.rank < n_) report.status = LdltStatus::kSingular;
  }
  return report;
}

void SparseLdlt::Solve(std::span<double> rhs) const {
  std::vector<double> work(n_);
  SolveWithFactor(View(), rhs.data(), work.data());
}

LdltFactorView SparseLdlt::View() const {
  LdltFactorView v;
  v.n = n_;
  v.blocks = SparseBlocks();
  v.perm = order_.perm.data();
  v.block_first = block_first_.data();
  v.row_ptr = row_ptr_.data();
  v.rows = rows_.data();
  v.value_ptr = value_ptr_.data();
  v.values = values_.data();
  v.d_inverse = d_inverse_.data();
  v.tail = static_cast<int>(tail_pivots_.size());
  v.tail_factor = tail_factor_.data();
  v.tail_pivots = tail_pivots_.data();
  return v;
}

int SparseLdlt::SparseBlocks() const {
  if (tail_pivots_.empty()) return static_cast<int>(block_first_.size()) - 1;
  return block_of_[n_ - static_cast<int>(tail_pivots_.size())];
}

std::int64_t SparseLdlt::factor_ints() const {
  const std::int64_t tail = static_cast<std::int64_t>(tail_pivots_.size());
  return n_ + 3 * (SparseBlocks() + 1) + row_ptr_[SparseBlocks()] + tail;
}

std::int64_t SparseLdlt::factor_doubles() const {
  const std::int64_t tail = static_cast<std::int64_t>(tail_pivots_.size());
  const int blocks = SparseBlocks();
  return value_ptr_[blocks] + 3 * static_cast<std::int64_t>(blocks) + tail * tail;
}

}  // namespace auvsim::linalg
