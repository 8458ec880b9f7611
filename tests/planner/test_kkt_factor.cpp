// The KKT factorisation behind Ipopt's MA27 interface (runtime/planner/kkt_factor.hpp) against
// independent oracles: LAPACK's symmetric eigenvalue solver (dsyev) for the inertia, the
// residual of the matrix itself for the solution, and MUMPS (Ipopt's other linear solver) for a
// whole solve.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <vector>

#include "frontend/errors.hpp"
#include "hs071.hpp"
#include "runtime/planner/ipopt_solver.hpp"
#include "runtime/planner/kkt_factor.hpp"
#include "runtime/planner/ma27_interface.hpp"
#include "runtime/planner/solver_nlp.hpp"

extern "C" void dsyev_(const char* jobz, const char* uplo, const int* n, double* a, const int* lda,
                       double* w, double* work, const int* lwork, int* info);

namespace safemotion::planner {
namespace {

using testing::Hs071;

// A symmetric matrix as entries (lower triangle) and densely.
struct Matrix {
  int n = 0;
  std::vector<int> row, col;
  std::vector<double> value;
  void add(int i, int j, double v) {
    row.push_back(std::max(i, j));
    col.push_back(std::min(i, j));
    value.push_back(v);
  }
  SymmetricPattern pattern() const { return {n, row.size(), row.data(), col.data()}; }
  std::vector<double> dense() const {
    std::vector<double> a(static_cast<size_t>(n * n), 0.0);
    for (size_t k = 0; k < row.size(); ++k) {
      a[static_cast<size_t>(row[k] * n + col[k])] += value[k];
      if (row[k] != col[k]) a[static_cast<size_t>(col[k] * n + row[k])] += value[k];
    }
    return a;
  }
};

// Counted on D A D with D = diag(1 / sqrt(max_j |a_ij|)), which has A's inertia (Sylvester) and
// entries of one scale: unscaled, dsyev miscounts systems whose weights span 20 decades.
int lapack_negative_eigenvalues(const Matrix& m) {
  std::vector<double> a = m.dense(), w(static_cast<size_t>(m.n)), d(static_cast<size_t>(m.n), 1.0);
  for (int i = 0; i < m.n; ++i) {
    double big = 0.0;
    for (int j = 0; j < m.n; ++j)
      big = std::max(big, std::abs(a[static_cast<size_t>(i * m.n + j)]));
    if (big > 0.0) d[static_cast<size_t>(i)] = 1.0 / std::sqrt(big);
  }
  for (int i = 0; i < m.n; ++i)
    for (int j = 0; j < m.n; ++j)
      a[static_cast<size_t>(i * m.n + j)] *= d[static_cast<size_t>(i)] * d[static_cast<size_t>(j)];
  const int lwork = 8 * m.n + 64;
  std::vector<double> work(static_cast<size_t>(lwork));
  int info = 0;
  dsyev_("N", "L", &m.n, a.data(), &m.n, w.data(), work.data(), &lwork, &info);
  EXPECT_EQ(info, 0);
  return static_cast<int>(std::count_if(w.begin(), w.end(), [](double x) { return x < 0.0; }));
}

// Ipopt's augmented system for NX variables, NC equality and ND inequality rows:
//   [W + Sx   0    Jc^T   Jd^T ]
//   [ 0       Ss   0      -I   ]
//   [ Jc      0    -dc    0    ]
//   [ Jd      -I   0      -dd  ]
// W a dense positive definite model, Jc and Jd sparse, Ss spread over SIGMA_DECADES decades
// (active rows have huge Ss, inactive ones tiny), DELTA_C on the equality block.
Matrix kkt(std::mt19937& rng, int nx, int nc, int nd, double sigma_decades, double delta_c) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Matrix m;
  m.n = nx + nd + nc + nd;
  const int s0 = nx, c0 = nx + nd, d0 = nx + nd + nc;
  std::vector<double> g(static_cast<size_t>(nx * nx));
  for (double& x : g) x = u(rng);
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j <= i; ++j) {
      double w = 0.0;
      for (int k = 0; k < nx; ++k)
        w += g[static_cast<size_t>(i * nx + k)] * g[static_cast<size_t>(j * nx + k)];
      m.add(i, j, w + (i == j ? 0.5 : 0.0));
    }
  auto sparse_row = [&](int r) {
    for (int j = 0; j < nx; ++j)
      if (u(rng) > 0.2 || j == r % nx) m.add(r, j, u(rng) * 10.0);
  };
  for (int c = 0; c < nc; ++c) {
    sparse_row(c0 + c);
    m.add(c0 + c, c0 + c, -delta_c);
  }
  for (int d = 0; d < nd; ++d) {
    const double sigma = std::pow(10.0, sigma_decades * u(rng));
    m.add(s0 + d, s0 + d, sigma);
    m.add(d0 + d, s0 + d, -1.0);
    sparse_row(d0 + d);
    m.add(d0 + d, d0 + d, 0.0);  // structurally present, as in Ipopt's matrix
  }
  return m;
}

// The same matrix with its nodes renumbered at random, each entry in a random triangle, and some
// entries split into two that sum to it (MA27's input may repeat an entry).
Matrix shuffled(const Matrix& m, std::mt19937& rng, std::vector<int>& order) {
  order.resize(static_cast<size_t>(m.n));
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Matrix out;
  out.n = m.n;
  for (size_t k = 0; k < m.row.size(); ++k) {
    int i = order[static_cast<size_t>(m.row[k])], j = order[static_cast<size_t>(m.col[k])];
    if (u(rng) < 0.5) std::swap(i, j);
    const double v = m.value[k];
    if (u(rng) < 0.2) {
      out.row.insert(out.row.end(), {i, j});
      out.col.insert(out.col.end(), {j, i});
      out.value.insert(out.value.end(), {0.25 * v, 0.75 * v});
    } else {
      out.row.push_back(i), out.col.push_back(j), out.value.push_back(v);
    }
  }
  return out;
}

struct Factored {
  KktFactorInfo info;
  std::vector<double> reals;
  std::vector<int> ints;
};

// ALIAS: the values are read from the start of the real array the factor is written to, as
// MA27 (and Ipopt's use of it) has them.
Factored factorise(const Matrix& m, double pivot_tolerance = 1e-8, bool alias = false) {
  std::vector<int> dense, partner;
  EXPECT_TRUE(split_kkt(m.pattern(), dense, partner));
  Factored f;
  f.reals.resize(alias ? m.value.size() : 1);
  f.ints.resize(1);
  for (int attempt = 0; attempt < 3; ++attempt) {
    if (alias) std::copy(m.value.begin(), m.value.end(), f.reals.begin());
    f.info = factorise_kkt(m.pattern(), alias ? f.reals.data() : m.value.data(), dense.data(),
                           partner.data(), pivot_tolerance, f.reals.data(), f.reals.size(),
                           f.ints.data(), f.ints.size());
    if (f.info.status == KktStatus::NeedReals) f.reals.resize(f.info.reals_needed);
    if (f.info.status == KktStatus::NeedInts) f.ints.resize(f.info.ints_needed);
    if (f.info.status == KktStatus::Ok || f.info.status == KktStatus::Singular) break;
  }
  return f;
}

// ||A x - b|| / (||A|| ||x|| + ||b||), infinity norms.
double relative_residual(const Matrix& m, const std::vector<double>& x,
                         const std::vector<double>& b) {
  const std::vector<double> a = m.dense();
  double r = 0.0, na = 0.0, nx = 0.0, nb = 0.0;
  for (int i = 0; i < m.n; ++i) {
    double ax = 0.0, row = 0.0;
    for (int j = 0; j < m.n; ++j) {
      ax += a[static_cast<size_t>(i * m.n + j)] * x[static_cast<size_t>(j)];
      row += std::abs(a[static_cast<size_t>(i * m.n + j)]);
    }
    r = std::max(r, std::abs(ax - b[static_cast<size_t>(i)]));
    na = std::max(na, row);
    nx = std::max(nx, std::abs(x[static_cast<size_t>(i)]));
    nb = std::max(nb, std::abs(b[static_cast<size_t>(i)]));
  }
  return r / (na * nx + nb);
}

std::vector<double> solve(const Factored& f, std::vector<double> b) {
  std::vector<double> work(static_cast<size_t>(std::max(1, f.info.dense_size)));
  solve_kkt(f.reals.data(), f.ints.data(), b.data(), work.data());
  return b;
}

TEST(BunchKaufman, SolvesIndefiniteMatricesAndCountsTheirNegativeEigenvalues) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int n : {1, 2, 3, 7, 20, 60}) {
    for (int zero_diagonal = 0; zero_diagonal < (n > 1 ? 2 : 1); ++zero_diagonal) {  // 2 x 2 pivots
      Matrix m;
      m.n = n;
      for (int i = 0; i < n; ++i)
        for (int j = 0; j <= i; ++j) m.add(i, j, i == j && zero_diagonal ? 0.0 : u(rng));
      std::vector<double> a = m.dense(), b(static_cast<size_t>(n));
      for (double& x : b) x = u(rng);
      std::vector<int> pivot(static_cast<size_t>(n));
      int negative = -1;
      ASSERT_TRUE(bunch_kaufman(a.data(), n, pivot.data(), negative)) << "n " << n;
      EXPECT_EQ(negative, lapack_negative_eigenvalues(m)) << "n " << n;
      std::vector<double> x = b;
      bunch_kaufman_solve(a.data(), n, pivot.data(), x.data());
      EXPECT_LT(relative_residual(m, x, b), 1e-13) << "n " << n;
      if (zero_diagonal) {
        EXPECT_TRUE(std::any_of(pivot.begin(), pivot.end(), [](int p) { return p < 0; }));
      }
    }
  }
}

TEST(BunchKaufman, AZeroColumnIsSingular) {
  Matrix m;
  m.n = 3;
  m.add(0, 0, 2.0);
  m.add(2, 0, 1.0);
  m.add(2, 2, 1.0);
  m.add(1, 1, 0.0);
  std::vector<double> a = m.dense();
  std::vector<int> pivot(3);
  int negative = 0;
  EXPECT_FALSE(bunch_kaufman(a.data(), 3, pivot.data(), negative));
}

TEST(KktFactor, TheVariablesAreTheDenseSetAndEveryRowAComponent) {
  std::mt19937 rng(1);
  const int nx = 12, nc = 3, nd = 40;
  const Matrix m = kkt(rng, nx, nc, nd, 2.0, 0.0);
  std::vector<int> dense, partner;
  ASSERT_TRUE(split_kkt(m.pattern(), dense, partner));
  for (int v = 0; v < m.n; ++v) {
    EXPECT_EQ(dense[static_cast<size_t>(v)], v < nx ? 1 : 0) << "node " << v;
    const int expected = v < nx || (v >= nx + nd && v < nx + nd + nc)
                             ? -1
                             : (v < nx + nd ? v + nd + nc : v - nd - nc);
    EXPECT_EQ(partner[static_cast<size_t>(v)], expected) << "node " << v;
  }
}

TEST(KktFactor, SolvesIpoptsSystemsWithTheirInertia) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    const int nx = 4 + trial % 9, nc = trial % 4, nd = 10 + 7 * trial;
    const double decades = trial % 2 ? 10.0 : 3.0, delta_c = trial % 3 ? 0.0 : 1e-8;
    const Matrix plain = kkt(rng, nx, nc, nd, decades, delta_c);
    std::vector<int> order;
    const Matrix m = trial % 2 ? shuffled(plain, rng, order) : plain;
    const Factored f = factorise(m, 1e-8, trial % 4 == 1);
    ASSERT_EQ(f.info.status, KktStatus::Ok) << "trial " << trial;
    EXPECT_EQ(f.info.negative_eigenvalues, lapack_negative_eigenvalues(m)) << "trial " << trial;
    EXPECT_EQ(f.info.negative_eigenvalues, nc + nd) << "trial " << trial;  // Ipopt's wish
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<double> b(static_cast<size_t>(m.n));
    for (double& x : b) x = u(rng);
    EXPECT_LT(relative_residual(m, solve(f, b), b), 1e-12) << "trial " << trial;
  }
}

TEST(KktFactor, BlocksWithTooMuchGrowthJoinTheDenseFactor) {
  std::mt19937 rng(5);
  const int nx = 6, nc = 1, nd = 50;
  const Matrix m = kkt(rng, nx, nc, nd, 12.0, 0.0);  // slack weights from 1e-12 to 1e12
  const Factored loose = factorise(m, 1e-16), strict = factorise(m, 1e-4);
  ASSERT_EQ(loose.info.status, KktStatus::Ok);
  ASSERT_EQ(strict.info.status, KktStatus::Ok);
  EXPECT_EQ(loose.info.dense_size, nx + nc);  // the equality's zero diagonal: always delayed
  EXPECT_GT(strict.info.dense_size, nx + nc);
  for (const Factored* f : {&loose, &strict}) {
    EXPECT_EQ(f->info.negative_eigenvalues, nc + nd);
    std::vector<double> b(static_cast<size_t>(m.n), 1.0);
    EXPECT_LT(relative_residual(m, solve(*f, b), b), 1e-10);
  }
}

// kkt(rng, 5, 2, 8, ...) with its second equality row (node 5 + 8 + 1) a copy of the first: the
// matrix is singular.
Matrix dependent_equalities(std::mt19937& rng) {
  Matrix m = kkt(rng, 5, 2, 8, 2.0, 0.0);
  const int c0 = 5 + 8;
  for (size_t k = 0; k < m.row.size(); ++k)
    if (m.row[k] == c0 + 1 && m.col[k] < 5) m.value[k] = 0.0;
  const size_t before = m.row.size();
  for (size_t k = 0; k < before; ++k)
    if (m.row[k] == c0 && m.col[k] < 5) m.add(c0 + 1, m.col[k], m.value[k]);
  return m;
}

TEST(KktFactor, DependentEqualitiesAreSingular) {
  std::mt19937 rng(9);
  EXPECT_EQ(factorise(dependent_equalities(rng)).info.status, KktStatus::Singular);
}

TEST(KktFactor, SaysHowMuchSpaceItNeedsAndIndicesOutOfRangeAreRefused) {
  std::mt19937 rng(11);
  const Matrix m = kkt(rng, 5, 1, 6, 2.0, 0.0);
  std::vector<int> dense, partner;
  ASSERT_TRUE(split_kkt(m.pattern(), dense, partner));
  std::vector<double> reals(4);
  std::vector<int> ints(1000);
  const KktFactorInfo small =
      factorise_kkt(m.pattern(), m.value.data(), dense.data(), partner.data(), 1e-8, reals.data(),
                    reals.size(), ints.data(), ints.size());
  EXPECT_EQ(small.status, KktStatus::NeedReals);
  reals.resize(small.reals_needed);
  EXPECT_EQ(factorise_kkt(m.pattern(), m.value.data(), dense.data(), partner.data(), 1e-8,
                          reals.data(), reals.size(), ints.data(), 2)
                .status,
            KktStatus::NeedInts);
  EXPECT_EQ(factorise_kkt(m.pattern(), m.value.data(), dense.data(), partner.data(), 1e-8,
                          reals.data(), reals.size(), ints.data(), ints.size())
                .status,
            KktStatus::Ok);

  Matrix bad = m;
  bad.row.back() = m.n;
  EXPECT_FALSE(split_kkt(bad.pattern(), dense, partner));
}

// The MA27 routines driven as Ipopt 3.11's Ma27TSolverInterface drives them: the analysis, then
// a factorisation into workspaces far too small, each -4 (reals) or -3 (integers) answered by
// fresh arrays of the size asked for (uninitialised: here NaN) with the values given again; then
// the solve. A singular matrix is -5, which Ipopt always takes as singular.
TEST(KktFactor, TheMa27RoutinesFollowIpoptsRetries) {
  const Ma27Routines ma27 = ma27_routines();
  std::mt19937 rng(13);
  std::vector<int> order;
  const Matrix m = shuffled(kkt(rng, 7, 2, 30, 10.0, 0.0), rng, order);
  int n = m.n, nz = static_cast<int>(m.row.size());
  std::vector<int> irn(m.row), icn(m.col);
  for (int& i : irn) ++i;
  for (int& j : icn) ++j;
  int icntl[30], info[20], nsteps = 0, iflag = 0, maxfrt = 0;
  double cntl[5], ops = 0.0;
  ma27.ma27id(icntl, cntl);
  int liw = 2 * (2 * nz + 3 * n + 1);
  std::vector<int> iw(static_cast<size_t>(liw)), ikeep(static_cast<size_t>(3 * n)),
      iw1(static_cast<size_t>(2 * n));
  ma27.ma27ad(&n, &nz, irn.data(), icn.data(), iw.data(), &liw, ikeep.data(), iw1.data(), &nsteps,
              &iflag, icntl, cntl, info, &ops);
  ASSERT_EQ(info[0], 0);
  EXPECT_GT(info[4], 0);
  EXPECT_GT(info[5], 0);
  int la = nz;
  liw = 8;
  std::vector<double> a;
  cntl[0] = 1e-8;
  int calls = 0;
  for (;; ++calls) {
    ASSERT_LT(calls, 4);
    a.assign(static_cast<size_t>(la), std::nan(""));
    iw.assign(static_cast<size_t>(liw), -7);
    std::copy(m.value.begin(), m.value.end(), a.begin());
    ma27.ma27bd(&n, &nz, irn.data(), icn.data(), a.data(), &la, iw.data(), &liw, ikeep.data(),
                &nsteps, &maxfrt, iw1.data(), icntl, cntl, info);
    if (info[0] == -4)
      la = 2 * info[1];
    else if (info[0] == -3)
      liw = 2 * info[1];
    else
      break;
  }
  EXPECT_GE(calls, 1);  // the first workspaces were too small
  ASSERT_EQ(info[0], 0);
  EXPECT_EQ(info[14], 2 + 30);
  std::vector<double> b(static_cast<size_t>(n)), x, w(static_cast<size_t>(maxfrt));
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (double& v : b) v = u(rng);
  x = b;
  std::vector<int> iw1_solve(static_cast<size_t>(nsteps));
  ma27.ma27cd(&n, a.data(), &la, iw.data(), &liw, w.data(), &maxfrt, x.data(), iw1_solve.data(),
              &nsteps, icntl, cntl);
  EXPECT_LT(relative_residual(m, x, b), 1e-12);

  // Dependent equalities: singular, -5.
  const Matrix singular = dependent_equalities(rng);
  n = singular.n;
  nz = static_cast<int>(singular.row.size());
  irn = singular.row;
  icn = singular.col;
  for (int& i : irn) ++i;
  for (int& j : icn) ++j;
  ikeep.assign(static_cast<size_t>(3 * n), 0);
  iw1.assign(static_cast<size_t>(2 * n), 0);
  liw = 2 * (2 * nz + 3 * n + 1);
  iw.assign(static_cast<size_t>(liw), 0);
  ma27.ma27ad(&n, &nz, irn.data(), icn.data(), iw.data(), &liw, ikeep.data(), iw1.data(), &nsteps,
              &iflag, icntl, cntl, info, &ops);
  la = 5 * info[4];
  liw = 5 * info[5];
  a.assign(static_cast<size_t>(la), 0.0);
  iw.assign(static_cast<size_t>(liw), 0);
  std::copy(singular.value.begin(), singular.value.end(), a.begin());
  ma27.ma27bd(&n, &nz, irn.data(), icn.data(), a.data(), &la, iw.data(), &liw, ikeep.data(),
              &nsteps, &maxfrt, iw1.data(), icntl, cntl, info);
  EXPECT_EQ(info[0], -5);

  // An index out of range: the analysis says so (Ipopt stops with a fatal error).
  irn.back() = n + 1;
  ma27.ma27ad(&n, &nz, irn.data(), icn.data(), iw.data(), &liw, ikeep.data(), iw1.data(), &nsteps,
              &iflag, icntl, cntl, info, &ops);
  EXPECT_EQ(info[0], 1);
}

// HS071 with its product row given twice, as p <= 30 and as -p <= -25, and declared a negated
// pair (SolverNlp::negated_rows): the adapter hands Ipopt one row 25 <= p <= 30, and the solve
// must reach HS071's optimum (p = 25 there) with every row of the program reported.
class Hs071Negated : public Hs071 {
 public:
  int num_constraints() const override { return 3; }
  void constraint_bounds(std::vector<double>& lo, std::vector<double>& hi) const override {
    const double inf = std::numeric_limits<double>::infinity();
    lo = {-inf, 40.0, -inf};
    hi = {30.0, 40.0, -25.0};
  }
  bool constraints(const double* x, double* g) override {
    double two[2];
    Hs071::constraints(x, two);
    g[0] = two[0], g[1] = two[1], g[2] = -two[0];
    return true;
  }
  const std::vector<std::pair<int, int>>& jacobian_structure() const override { return structure_; }
  bool jacobian_values(const double* x, double* v) override {
    Hs071::jacobian_values(x, v);
    for (int i = 0; i < 4; ++i) v[8 + i] = -v[i];
    return true;
  }
  std::vector<int> negated_rows() const override { return {-1, -1, 0}; }

 private:
  std::vector<std::pair<int, int>> structure_ = {{0, 0}, {0, 1}, {0, 2}, {0, 3}, {1, 0}, {1, 1},
                                                 {1, 2}, {1, 3}, {2, 0}, {2, 1}, {2, 2}, {2, 3}};
};

TEST(KktFactor, ANegatedPairIsOneTwoSidedRowForIpopt) {
  IpoptSettings settings;
  settings.tol = 1e-10;
  Hs071Negated nlp;
  const SolveOutcome out = solve_with_ipopt(nlp, {1.0, 5.0, 5.0, 1.0}, settings);
  ASSERT_TRUE(out.converged) << out.status;
  const std::vector<double> known = {1.0, 4.74299963, 3.82114998, 1.37940829};
  for (size_t i = 0; i < 4; ++i) EXPECT_NEAR(out.x[i], known[i], 1e-6) << i;
}

// Limits that cross (p <= 20 and p >= 25): the pair stays two rows, so Ipopt gets no row with
// lower > upper (it would stop with an exception) and ends as for any infeasible program.
class Hs071Crossing : public Hs071Negated {
 public:
  void constraint_bounds(std::vector<double>& lo, std::vector<double>& hi) const override {
    Hs071Negated::constraint_bounds(lo, hi);
    hi[0] = 20.0;
  }
};

TEST(KktFactor, APairWhoseBoundsCrossStaysTwoRows) {
  Hs071Crossing nlp;
  const SolveOutcome out = solve_with_ipopt(nlp, {1.0, 5.0, 5.0, 1.0}, IpoptSettings{});
  EXPECT_FALSE(out.converged);
  EXPECT_EQ(out.status.find("exception"), std::string::npos) << out.status;
  EXPECT_FALSE(out.x.empty()) << out.status;
}

// A pairing that breaks negated_rows' contract is a programming error, not a quiet drop.
class Hs071BadPairs : public Hs071Negated {
 public:
  std::vector<int> negated_rows() const override { return {-1, 2, 0}; }
};

TEST(KktFactor, ABrokenPairingIsAnInternalError) {
  Hs071BadPairs nlp;
  EXPECT_THROW(solve_with_ipopt(nlp, {1.0, 5.0, 5.0, 1.0}, IpoptSettings{}), InternalError);
}

TEST(KktFactor, IpoptSolvesWithItAsWithMumps) {
  IpoptSettings settings;
  settings.tol = 1e-10;
  Hs071 a, b;
  const SolveOutcome ours = solve_with_ipopt(a, {1.0, 5.0, 5.0, 1.0}, settings);
  settings.extra_options = {"linear_solver=mumps"};
  const SolveOutcome mumps = solve_with_ipopt(b, {1.0, 5.0, 5.0, 1.0}, settings);
  ASSERT_TRUE(ours.converged) << ours.status;
  ASSERT_TRUE(mumps.converged) << mumps.status;
  const std::vector<double> known = {1.0, 4.74299963, 3.82114998, 1.37940829};
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(ours.x[i], known[i], 1e-6) << i;
    EXPECT_NEAR(ours.x[i], mumps.x[i], 1e-8) << i;
  }
  EXPECT_NEAR(ours.cost, 17.0140173, 1e-6);
}

}  // namespace
}  // namespace safemotion::planner
