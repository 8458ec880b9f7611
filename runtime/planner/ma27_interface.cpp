#include "runtime/planner/ma27_interface.hpp"

#include <coin/HSLLoader.h>

#include <algorithm>
#include <mutex>
#include <type_traits>
#include <vector>

#include "runtime/planner/kkt_factor.hpp"

namespace safemotion::planner {
namespace {

// MA27's arguments (HSL's documentation): Fortran arrays, 1-based indices; INFO(1) is the
// status, INFO(2) a size or rank, INFO(5) and INFO(6) the real and integer space to allocate,
// INFO(15) the negative eigenvalues. The split is kept in IKEEP (3N integers Ipopt holds from the
// analysis to every factorisation): split_kkt's D flags, then each node's partner.

struct Pattern {
  std::vector<int> row, col;
  SymmetricPattern view;
};

// The pattern 0-based, in a thread's buffers (Ipopt passes the same one at every iteration).
const Pattern& zero_based(int n, int nz, const int* irn, const int* icn) {
  thread_local Pattern p;
  p.row.resize(static_cast<size_t>(nz));
  p.col.resize(static_cast<size_t>(nz));
  for (size_t k = 0; k < p.row.size(); ++k) p.row[k] = irn[k] - 1, p.col[k] = icn[k] - 1;
  p.view = {n, p.row.size(), p.row.data(), p.col.data()};
  return p;
}

extern "C" void kkt_ma27id(ipfint* icntl, double* cntl) {
  std::fill(icntl, icntl + 30, 0);
  std::fill(cntl, cntl + 5, 0.0);
  cntl[0] = 0.1;  // MA27's default pivot tolerance; Ipopt sets its ma27_pivtol before each use
}

extern "C" void kkt_ma27ad(ipfint* n, ipfint* nz, const ipfint* irn, const ipfint* icn, ipfint*,
                           ipfint*, ipfint* ikeep, ipfint*, ipfint* nsteps, ipfint*, ipfint*,
                           double*, ipfint* info, double* ops) {
  std::fill(info, info + 20, 0);
  *ops = 0.0;
  *nsteps = 1;
  const Pattern& p = zero_based(*n, *nz, irn, icn);
  std::vector<int> dense, partner;
  if (!split_kkt(p.view, dense, partner)) {
    info[0] = 1;  // an index out of range: Ipopt stops with a fatal error
    return;
  }
  const size_t nn = static_cast<size_t>(*n), entries = static_cast<size_t>(*nz);
  const size_t nd = static_cast<size_t>(std::count(dense.begin(), dense.end(), 1));
  for (size_t v = 0; v < nn; ++v) {
    ikeep[v] = dense[v];
    ikeep[nn + v] = partner[v];
  }
  // Space for the factor without delays (factorise_kkt asks for more when it delays blocks).
  info[4] = static_cast<ipfint>(nd * nd + 3 * nn + 2 * entries + 1);
  info[5] = static_cast<ipfint>(3 + 6 * nn + entries + 1);
}

extern "C" void kkt_ma27bd(ipfint* n, ipfint* nz, const ipfint* irn, const ipfint* icn, double* a,
                           ipfint* la, ipfint* iw, ipfint* liw, ipfint* ikeep, ipfint*,
                           ipfint* maxfrt, ipfint*, ipfint*, double* cntl, ipfint* info) {
  std::fill(info, info + 20, 0);
  const Pattern& p = zero_based(*n, *nz, irn, icn);
  const KktFactorInfo f = factorise_kkt(p.view, a, ikeep, ikeep + *n, cntl[0], a,
                                        static_cast<size_t>(*la), iw, static_cast<size_t>(*liw));
  *maxfrt = std::max(1, f.dense_size);
  switch (f.status) {
    case KktStatus::Ok:
      info[14] = f.negative_eigenvalues;
      return;
    case KktStatus::Singular:
      // MA27's "singular" (-5), which Ipopt 3.11 takes as such whatever ma27_ignore_singularity
      // says: with 3 (rank deficient) it may call the solve, and no factor was written.
      info[0] = -5;
      return;
    case KktStatus::NeedReals:
      info[0] = -4;
      info[1] = static_cast<ipfint>(f.reals_needed);
      return;
    case KktStatus::NeedInts:
      info[0] = -3;
      info[1] = static_cast<ipfint>(f.ints_needed);
      return;
  }
}

extern "C" void kkt_ma27cd(ipfint*, double* a, ipfint*, ipfint* iw, ipfint*, double* w, ipfint*,
                           double* rhs, ipfint*, ipfint*, ipfint*, double*) {
  solve_kkt(a, iw, rhs, w);
}

}  // namespace

static_assert(std::is_same_v<ipfint, int>, "Ma27Routines declares MA27's integers as int");

Ma27Routines ma27_routines() { return {kkt_ma27id, kkt_ma27ad, kkt_ma27bd, kkt_ma27cd}; }

void install_kkt_factor() {
  static std::once_flag once;
  std::call_once(once, [] { LSL_setMA27(kkt_ma27ad, kkt_ma27bd, kkt_ma27cd, kkt_ma27id); });
}

}  // namespace safemotion::planner
