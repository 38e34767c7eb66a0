#pragma once
// A sparse symmetric-indefinite LDL^T factorization for the small KKT systems of Ipopt's MPC
// problems (a few hundred to a few thousand rows): P A P^T = L D L^T with L unit lower
// triangular and D block diagonal of 1x1 and 2x2 pivots, which gives the exact inertia.
//
// The pivot order is chosen once from the values of the first matrix (ChooseOrder): rows with a
// negligible diagonal (KKT constraint rows) are paired into 2x2 pivots with the coupled column
// whose pivot grows L least, rows left without a partner go last, and a minimum-degree order on
// the resulting blocks keeps the fill low. Later factorizations of matrices with the same pattern
// reuse the order and its symbolic structure, and test every pivot against the threshold
// `pivot_tolerance` (Duff-Reid: no entry of L above 1/tolerance). A failed pivot with many rows
// after it delays its rows to the end of a new order for that matrix; when a pivot fails near the
// end (or the reorders fail too), the Schur complement of the rows from it on, the "tail", is
// factored densely by LAPACK's Bunch-Kaufman (dsytrf), as a multifrontal solver factors its delayed
// pivots at the root. A pivot numerically zero in the tail reports the matrix singular, with its
// rank; the inertia is that of the sparse part's D plus the tail's (Sylvester). Memory of the
// ordering is quadratic in the number of pivot blocks (bitset adjacency).

#include <cstdint>
#include <span>
#include <vector>

namespace auvsim::linalg {

// A symmetric matrix's pattern as coordinate triplets, 0-based; an entry and its transpose
// are the same entry, and repeated triplets are summed.
struct SymmetricPattern {
  int n = 0;
  std::vector<int> rows, cols;
};

// Elimination order: position k eliminates original row perm[k]; pairs_with_next[k] != 0 makes
// positions k and k+1 one 2x2 pivot.
struct PivotOrder {
  std::vector<int> perm;
  std::vector<std::uint8_t> pairs_with_next;
};

enum class LdltStatus {
  kOk,
  kSingular,    // a pivot was numerically zero; the factor is not usable
  kBadPattern,  // n < 1, or an index outside 0..n-1 (see SparseLdlt::Analyse)
};

struct LdltReport {
  LdltStatus status = LdltStatus::kOk;
  int negative_eigenvalues = 0;
  int rank = 0;            // n when kOk; the numerically nonzero pivots when kSingular
  bool reordered = false;  // the stored order failed a pivot test and was replaced
  int dense_tail = 0;      // rows factored densely (see LdltFactorView::tail)
};

// The factor as flat arrays, in the permuted numbering: block b < blocks covers positions
// block_first[b] .. block_first[b+1]-1; below its diagonal block it has rows
// rows[row_ptr[b] .. row_ptr[b+1]-1] (ascending) and values (column-major, one column per
// position of the block) from values[value_ptr[b]]; d_inverse holds D_b^{-1} as (11, 21, 22).
// The last `tail` positions (from block_first[blocks] = n - tail) are the Schur complement
// left after those blocks, factored by dsytrf: `tail_factor` (lower, tail x tail) and
// `tail_pivots`.
struct LdltFactorView {
  int n = 0;
  int blocks = 0;
  const int* perm = nullptr;
  const int* block_first = nullptr;
  const int* row_ptr = nullptr;
  const int* rows = nullptr;
  const int* value_ptr = nullptr;
  const double* values = nullptr;
  const double* d_inverse = nullptr;
  int tail = 0;
  const double* tail_factor = nullptr;
  const int* tail_pivots = nullptr;
};

// Solves L D L^T (P x) = P b in place on `rhs` (length n); `work` has length n.
void SolveWithFactor(const LdltFactorView& factor, double* rhs, double* work);

class SparseLdlt {
 public:
  // Fixes the pattern. Returns kBadPattern (and keeps nothing) for n < 1, mismatched arrays or
  // out-of-range indices; `bad_entries` then counts the out-of-range triplets.
  LdltStatus Analyse(const SymmetricPattern& pattern, int* bad_entries = nullptr);
  int n() const { return n_; }
  int triplets() const { return static_cast<int>(entry_of_triplet_.size()); }

  // Chooses a pivot order from `values` (one per triplet); rows in `delayed` go last.
  PivotOrder ChooseOrder(std::span<const double> values, std::span<const int> delayed = {}) const;
  // Uses `order` (a permutation of 0..n-1 with valid pairs, e.g. a stored ChooseOrder result)
  // for the next factorizations; false if it is not one.
  bool SetOrder(const PivotOrder& order);
  // Forgets the order: the next Factorize chooses one from its values.
  void ResetOrder() { order_ = {}; }
  const PivotOrder& order() const { return order_; }
  bool has_order() const { return !order_.perm.empty(); }

  // Factors the matrix with `values` (one per triplet). Without an order, chooses one first.
  LdltReport Factorize(std::span<const double> values, double pivot_tolerance);
  // After a kOk Factorize: solves A x = b in place.
  void Solve(std::span<double> rhs) const;

  // The factor of the last kOk Factorize.
  LdltFactorView View() const;
  // Sizes of View()'s arrays (ints, doubles); for the current order alone until a Factorize.
  std::int64_t factor_ints() const;
  std::int64_t factor_doubles() const;

 private:
  // The symbolic structure of `order_` into the members below.
  void BuildSymbolic();
  // Assembles `values` and eliminates; returns the first failing block or -1.
  int NumericFactor(std::span<const double> values, double pivot_tolerance, int* negative);
  // Block j's columns of the Schur complement after eliminating blocks 0..eliminated-1, into
  // work0_ and work1_ at the block's positions and its rows.
  void AccumulateBlock(int j, int eliminated);
  // Tests block j's accumulated pivot; when it passes, stores its D, D^{-1} and L columns.
  bool EliminateBlock(int j, double pivot_tolerance, int* negative);
  void ClearBlock(int j);
  // Factors the Schur complement from block first_block on densely into tail_factor_ and
  // tail_pivots_; returns its numerical rank, its negative eigenvalues in `negative`.
  int FactorTail(int first_block, int* negative);
  // Blocks eliminated sparsely: all of them, or those before the dense tail.
  int SparseBlocks() const;

  int n_ = 0;
  // Unique lower-triangle entries (row >= col) of the pattern, and the entry of each triplet.
  std::vector<int> entry_row_, entry_col_, entry_of_triplet_;
  PivotOrder order_;
  // Symbolic structure of order_ (see LdltFactorView) and where each entry is assembled:
  // slot >= 0 an index into values_, slot < 0 the diagonal block slot -1 - slot in d_.
  std::vector<int> block_first_, block_of_, row_ptr_, rows_, value_ptr_, entry_slot_;
  // For block J: the earlier blocks K with rows in J, and where those rows start in K.
  std::vector<int> update_ptr_, update_block_, update_pos_;
  std::vector<double> values_, d_, d_inverse_, work0_, work1_;
  std::vector<double> row_scale_;  // largest entry of each row of the matrix being factored
  std::vector<double> tail_factor_;
  std::vector<int> tail_pivots_;
};

}  // namespace auvsim::linalg
