// A factorisation of the symmetric indefinite systems an interior-point method solves at every
// iteration (Ipopt's augmented KKT matrix), for programs with few variables and many constraint
// rows: a step's 61 variables against its 750 to 1,300 rows.
//
// MUMPS treats that matrix as a general sparse one: its fronts group each grid point's rows into
// dense blocks, and half of a solve's time went to their reference-BLAS updates
// (docs/PERFORMANCE.md, issue 15 part 2). Here the structure is used instead:
//
//   split     the nodes of highest degree (the variables) form the dense set D, the fewest of them
//             that leave every other node in a component of at most two (a row's slack and its
//             multiplier, or an equality's multiplier alone), found once from the pattern;
//   eliminate each component is one pivot block P (1 x 1 or 2 x 2) whose only other neighbours lie
//             in D: L = B P^-1 and D's matrix loses B P^-1 B^T (B: the block's entries in D's
//             rows). A block whose growth max |L| exceeds 1 / pivot_tolerance, or whose P is
//             singular, is not eliminated: its nodes join D (threshold pivoting's delay);
//   dense     D's matrix by Bunch-Kaufman LDL^T (1 x 1 and 2 x 2 pivots, LAPACK dsytf2's rule).
//
// The inertia (the number of negative eigenvalues, which Ipopt checks to correct the Hessian) is
// the blocks' plus the dense factor's, by Sylvester's law. Nothing here calls a BLAS, so a
// factorisation rounds the same way on every machine.
//
// Not a general sparse solver: a component with no neighbour in D is accepted however badly its
// block is conditioned, and a 2 x 2 block's determinant a c - b^2 may cancel. Ipopt's blocks
// have a = Sigma_s > 0 and c = -delta <= 0, so both terms have one sign there.
//
// The factor lives in two flat arrays the caller owns (Ipopt's MA27 workspaces A and IW,
// ma27_interface.cpp), so a factorisation keeps no state of its own.
#pragma once

#include <cstddef>
#include <vector>

namespace safemotion::planner {

/// A symmetric matrix's pattern or entries: N nodes, entries (row[k], col[k]) 0-based, each
/// off-diagonal pair once in either triangle or several times (values summed).
struct SymmetricPattern {
  int n = 0;
  size_t nz = 0;
  const int* row = nullptr;
  const int* col = nullptr;
};

/// The split of PATTERN's nodes: dense[v] is 1 for a node of D; partner[v] is the other node of
/// v's component, or -1. False (nothing written) when an index is outside [0, n).
bool split_kkt(const SymmetricPattern& pattern, std::vector<int>& dense, std::vector<int>& partner);

enum class KktStatus {
  Ok,
  Singular,   // a zero pivot in the dense factor: the matrix is singular
  NeedReals,  // the real array is too small: reals_needed entries
  NeedInts,   // the integer array is too small: ints_needed entries
};

struct KktFactorInfo {
  KktStatus status = KktStatus::Ok;
  int negative_eigenvalues = 0;
  int dense_size = 0;  // D after delays
  size_t reals_needed = 0, ints_needed = 0;
};

/// Factorises the matrix with PATTERN and VALUES (one per entry) under the split (split_kkt's
/// DENSE and PARTNER, n entries each),
/// accepting a pivot block when max |L| <= 1 / pivot_tolerance. Writes the factor to REALS and
/// INTS (their sizes NREALS, NINTS); VALUES may alias REALS (they are read first).
KktFactorInfo factorise_kkt(const SymmetricPattern& pattern, const double* values, const int* dense,
                            const int* partner, double pivot_tolerance, double* reals,
                            size_t nreals, int* ints, size_t nints);

/// Solves with the factor in REALS and INTS for one right-hand side RHS (the matrix's n entries,
/// overwritten by the solution); WORK holds at least dense_size entries.
void solve_kkt(const double* reals, const int* ints, double* rhs, double* work);

/// A dense symmetric matrix's Bunch-Kaufman factor P A P^T = L D L^T (lower, column-major, in
/// place, LAPACK dsytf2's pivoting with alpha = (1 + sqrt 17) / 8). PIVOT[k] >= 0: a 1 x 1 pivot
/// at k with rows k and PIVOT[k] swapped; PIVOT[k] = PIVOT[k + 1] = -(p + 1): a 2 x 2 pivot at
/// k, k + 1 with rows k + 1 and p swapped. Returns false when a pivot is zero (singular).
/// Counts the negative eigenvalues of D (those of A) in NEGATIVE.
bool bunch_kaufman(double* a, int n, int* pivot, int& negative);
/// Solves A x = b in place with bunch_kaufman's factor.
void bunch_kaufman_solve(const double* a, int n, const int* pivot, double* b);

}  // namespace safemotion::planner
