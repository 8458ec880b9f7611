#include "runtime/planner/kkt_factor.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

namespace safemotion::planner {
namespace {

// Header of the integer array: dense size, blocks, L entries, then the lists (solve_kkt).
constexpr size_t kHeader = 3;

int find_root(std::vector<int>& up, int v) {
  while (up[static_cast<size_t>(v)] != v) {
    up[static_cast<size_t>(v)] = up[static_cast<size_t>(up[static_cast<size_t>(v)])];
    v = up[static_cast<size_t>(v)];
  }
  return v;
}

// Whether removing the K highest-ranked nodes leaves components of at most two nodes.
bool components_small(int n, const std::vector<std::pair<int, int>>& edges,
                      const std::vector<int>& rank, int k) {
  std::vector<int> up(static_cast<size_t>(n)), size(static_cast<size_t>(n), 1);
  std::iota(up.begin(), up.end(), 0);
  for (const auto& [a, b] : edges) {
    if (rank[static_cast<size_t>(a)] < k || rank[static_cast<size_t>(b)] < k) continue;
    const int ra = find_root(up, a), rb = find_root(up, b);
    if (ra == rb) continue;
    up[static_cast<size_t>(rb)] = ra;
    size[static_cast<size_t>(ra)] += size[static_cast<size_t>(rb)];
    if (size[static_cast<size_t>(ra)] > 2) return false;
  }
  return true;
}

// An eliminated component: its nodes (second -1 for a 1 x 1 block), P^-1 (p00, p01, p11) and
// its rows of L = B P^-1 on D's positions.
struct Block {
  int node[2] = {-1, -1};
  double inverse[3] = {0.0, 0.0, 0.0};
  size_t first = 0, count = 0;  // its entries of l_target / l_value
};

// factorise_kkt's arrays, kept from one factorisation to the next of a thread (Ipopt factorises
// a matrix of the same pattern at every iteration): allocating them anew faulted their pages in
// each time.
struct Scratch {
  std::vector<double> diagonal, to_partner, l_value, b_value, c;
  std::vector<std::pair<int, double>> among_dense, to_dense;
  std::vector<size_t> start, fill, ends;
  std::vector<char> in_dense;
  std::vector<Block> blocks;
  std::vector<int> l_node, dense_nodes, position, pivot;
};

}  // namespace

bool split_kkt(const SymmetricPattern& p, std::vector<int>& dense, std::vector<int>& partner) {
  std::vector<std::pair<int, int>> edges;
  edges.reserve(p.nz);
  for (size_t k = 0; k < p.nz; ++k) {
    const int i = p.row[k], j = p.col[k];
    if (i < 0 || i >= p.n || j < 0 || j >= p.n) return false;
    if (i != j) edges.emplace_back(std::min(i, j), std::max(i, j));
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  const size_t n = static_cast<size_t>(p.n);
  std::vector<int> degree(n, 0), order(n), rank(n);
  for (const auto& [a, b] : edges)
    ++degree[static_cast<size_t>(a)], ++degree[static_cast<size_t>(b)];
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return degree[static_cast<size_t>(a)] > degree[static_cast<size_t>(b)];
  });
  for (size_t r = 0; r < n; ++r) rank[static_cast<size_t>(order[r])] = static_cast<int>(r);
  // The fewest highest-degree nodes that leave small components: removing more never merges
  // components, so the property is monotone in the count.
  int lo = 0, hi = p.n;
  while (lo < hi) {
    const int mid = lo + (hi - lo) / 2;
    if (components_small(p.n, edges, rank, mid))
      hi = mid;
    else
      lo = mid + 1;
  }
  dense.assign(n, 0);
  partner.assign(n, -1);
  for (size_t v = 0; v < n; ++v) dense[v] = rank[v] < lo ? 1 : 0;
  for (const auto& [a, b] : edges)
    if (!dense[static_cast<size_t>(a)] && !dense[static_cast<size_t>(b)]) {
      partner[static_cast<size_t>(a)] = b;
      partner[static_cast<size_t>(b)] = a;
    }
  return true;
}

KktFactorInfo factorise_kkt(const SymmetricPattern& p, const double* values, const int* dense,
                            const int* partner, double pivot_tolerance, double* reals,
                            size_t nreals, int* ints, size_t nints) {
  const size_t n = static_cast<size_t>(p.n);
  // The entries, summed: diagonals, each component node's entry to its partner and to D's
  // nodes, and the entries among D's nodes.
  thread_local Scratch ws;
  std::vector<double>&diagonal = ws.diagonal, &to_partner = ws.to_partner;
  diagonal.assign(n, 0.0);
  to_partner.assign(n, 0.0);
  std::vector<std::pair<int, double>>& among_dense = ws.among_dense;  // (entry k, value): D to D
  among_dense.clear();
  std::vector<size_t>& start = ws.start;
  start.assign(n + 1, 0);
  for (size_t k = 0; k < p.nz; ++k) {
    const int i = p.row[k], j = p.col[k];
    if (i == j || dense[static_cast<size_t>(i)] == dense[static_cast<size_t>(j)]) continue;
    ++start[static_cast<size_t>(dense[static_cast<size_t>(i)] ? j : i) + 1];
  }
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<std::pair<int, double>>& to_dense =
      ws.to_dense;  // per component node: (D node, value)
  to_dense.resize(start[n]);
  std::vector<size_t>& fill = ws.fill;
  fill.assign(start.begin(), start.end() - 1);
  for (size_t k = 0; k < p.nz; ++k) {
    const int i = p.row[k], j = p.col[k];
    const double v = values[k];
    const bool di = dense[static_cast<size_t>(i)] != 0, dj = dense[static_cast<size_t>(j)] != 0;
    if (i == j)
      diagonal[static_cast<size_t>(i)] += v;
    else if (di && dj)
      among_dense.emplace_back(static_cast<int>(k), v);
    else if (!di && !dj)
      to_partner[static_cast<size_t>(i)] += v, to_partner[static_cast<size_t>(j)] += v;
    else
      to_dense[fill[static_cast<size_t>(di ? j : i)]++] = {di ? i : j, v};
  }
  // Each node's entries to D sorted by node, duplicates summed (in place; ends[v] marks the end).
  std::vector<size_t>& ends = ws.ends;
  ends.resize(n);
  for (size_t v = 0; v < n; ++v) {
    auto b = to_dense.begin() + static_cast<long>(start[v]),
         e = to_dense.begin() + static_cast<long>(start[v + 1]);
    std::sort(b, e, [](const auto& x, const auto& y) { return x.first < y.first; });
    auto out = b;
    for (auto it = b; it != e; ++it) {
      if (out != b && (out - 1)->first == it->first)
        (out - 1)->second += it->second;
      else
        *out++ = *it;
    }
    ends[v] = static_cast<size_t>(out - to_dense.begin());
  }

  // Pivot blocks: accepted, or their nodes delayed into D.
  const double max_growth = pivot_tolerance > 0.0 ? 1.0 / pivot_tolerance : HUGE_VAL;
  std::vector<char>& in_dense = ws.in_dense;
  in_dense.assign(dense, dense + n);
  std::vector<Block>& blocks = ws.blocks;
  std::vector<int>& l_node = ws.l_node;       // L's rows as nodes (positions in D once D is known)
  std::vector<double>& l_value = ws.l_value;  // two per row
  std::vector<double>& b_value = ws.b_value;  // B's entries, two per row, for the Schur update
  blocks.clear();
  l_node.clear();
  l_value.clear();
  b_value.clear();
  int block_negative = 0;
  for (size_t v = 0; v < n; ++v) {
    if (dense[v]) continue;
    const int w = partner[v];
    if (w >= 0 && static_cast<size_t>(w) < v) continue;  // its block began at w
    Block blk;
    blk.node[0] = static_cast<int>(v);
    blk.node[1] = w;
    blk.first = l_node.size();
    double inv[3];
    int negative = 0;
    bool ok = true;
    if (w < 0) {
      const double d = diagonal[v];
      ok = d != 0.0 && std::isfinite(d);
      inv[0] = 1.0 / d, inv[1] = inv[2] = 0.0;
      negative = d < 0.0 ? 1 : 0;
    } else {
      const double a = diagonal[v], b = to_partner[v], c = diagonal[static_cast<size_t>(w)];
      const double det = a * c - b * b;
      ok = det != 0.0 && std::isfinite(det);
      inv[0] = c / det, inv[1] = -b / det, inv[2] = a / det;
      negative = det < 0.0 ? 1 : (a < 0.0 ? 2 : 0);
    }
    // B's rows: the union of both nodes' D neighbours (each list sorted by node).
    size_t i = start[v], j = w >= 0 ? start[static_cast<size_t>(w)] : 0;
    const size_t ie = ends[v], je = w >= 0 ? ends[static_cast<size_t>(w)] : 0;
    double growth = 0.0;
    while (ok && (i < ie || j < je)) {
      int node;
      double b0 = 0.0, b1 = 0.0;
      if (j >= je || (i < ie && to_dense[i].first < to_dense[j].first)) {
        node = to_dense[i].first, b0 = to_dense[i++].second;
      } else if (i >= ie || to_dense[j].first < to_dense[i].first) {
        node = to_dense[j].first, b1 = to_dense[j++].second;
      } else {
        node = to_dense[i].first, b0 = to_dense[i++].second, b1 = to_dense[j++].second;
      }
      const double l0 = b0 * inv[0] + b1 * inv[1], l1 = b0 * inv[1] + b1 * inv[2];
      if (!std::isfinite(l0) || !std::isfinite(l1)) ok = false;  // max ignores a NaN
      growth = std::max({growth, std::abs(l0), std::abs(l1)});
      l_node.push_back(node);
      l_value.insert(l_value.end(), {l0, l1});
      b_value.insert(b_value.end(), {b0, b1});
    }
    if (!ok || !(growth <= max_growth)) {  // delayed: its nodes are factorised with D's
      l_node.resize(blk.first);
      l_value.resize(2 * blk.first);
      b_value.resize(2 * blk.first);
      in_dense[v] = 1;
      if (w >= 0) in_dense[static_cast<size_t>(w)] = 1;
      continue;
    }
    std::copy(inv, inv + 3, blk.inverse);
    blk.count = l_node.size() - blk.first;
    block_negative += negative;
    blocks.push_back(blk);
  }

  // D's matrix: its entries, the delayed blocks' entries, less every block's B P^-1 B^T.
  std::vector<int>&dense_nodes = ws.dense_nodes, &position = ws.position;
  dense_nodes.clear();
  position.assign(n, -1);
  for (size_t v = 0; v < n; ++v)
    if (in_dense[v]) {
      position[v] = static_cast<int>(dense_nodes.size());
      dense_nodes.push_back(static_cast<int>(v));
    }
  const size_t nd = dense_nodes.size();
  std::vector<double>& c = ws.c;
  c.assign(nd * nd, 0.0);
  auto add = [&](int a, int b, double value) {  // lower triangle, column-major
    size_t pa = static_cast<size_t>(position[static_cast<size_t>(a)]),
           pb = static_cast<size_t>(position[static_cast<size_t>(b)]);
    if (pa < pb) std::swap(pa, pb);
    c[pa + pb * nd] += value;
  };
  for (const int v : dense_nodes) {
    const size_t u = static_cast<size_t>(v);
    add(v, v, diagonal[u]);
    if (dense[u]) continue;  // a delayed node: its entries to its partner and to D
    if (partner[u] > v) add(v, partner[u], to_partner[u]);
    for (size_t e = start[u]; e < ends[u]; ++e) add(v, to_dense[e].first, to_dense[e].second);
  }
  for (const auto& [k, value] : among_dense) add(p.row[k], p.col[k], value);
  for (int& node : l_node) node = position[static_cast<size_t>(node)];
  // A block's rows are in increasing node order, so in increasing position: row r's entries of
  // the lower triangle are its products with rows first..r.
  for (const Block& blk : blocks)
    for (size_t r = blk.first; r < blk.first + blk.count; ++r) {
      const double l0 = l_value[2 * r], l1 = l_value[2 * r + 1];
      double* column_r = c.data() + static_cast<size_t>(l_node[r]);
      for (size_t q = blk.first; q <= r; ++q)
        column_r[static_cast<size_t>(l_node[q]) * nd] -=
            l0 * b_value[2 * q] + l1 * b_value[2 * q + 1];
    }

  KktFactorInfo info;
  info.dense_size = static_cast<int>(nd);
  info.reals_needed = nd * nd + 3 * blocks.size() + 2 * l_node.size();
  info.ints_needed = kHeader + 2 * nd + 4 * blocks.size() + l_node.size();
  // Before the dense factorisation: Ipopt calls again with more space, and factorises again.
  if (info.reals_needed > nreals) {
    info.status = KktStatus::NeedReals;
    return info;
  }
  if (info.ints_needed > nints) {
    info.status = KktStatus::NeedInts;
    return info;
  }
  std::vector<int>& pivot = ws.pivot;
  pivot.resize(nd);
  int dense_negative = 0;
  const bool regular = bunch_kaufman(c.data(), static_cast<int>(nd), pivot.data(), dense_negative);
  info.negative_eigenvalues = block_negative + dense_negative;
  if (!regular) {
    info.status = KktStatus::Singular;
    return info;
  }
  // Reals: D's factor, each block's P^-1, L's values. Ints: the header, D's nodes, its pivots,
  // each block's nodes and extent, L's rows.
  double* r = std::copy(c.begin(), c.end(), reals);
  for (const Block& blk : blocks) r = std::copy(blk.inverse, blk.inverse + 3, r);
  std::copy(l_value.begin(), l_value.end(), r);
  ints[0] = static_cast<int>(nd);
  ints[1] = static_cast<int>(blocks.size());
  ints[2] = static_cast<int>(l_node.size());
  int* t = std::copy(dense_nodes.begin(), dense_nodes.end(), ints + kHeader);
  t = std::copy(pivot.begin(), pivot.end(), t);
  for (const Block& blk : blocks) {
    *t++ = blk.node[0];
    *t++ = blk.node[1];
    *t++ = static_cast<int>(blk.first);
    *t++ = static_cast<int>(blk.count);
  }
  std::copy(l_node.begin(), l_node.end(), t);
  return info;
}

void solve_kkt(const double* reals, const int* ints, double* rhs, double* work) {
  const size_t nd = static_cast<size_t>(ints[0]), nb = static_cast<size_t>(ints[1]);
  const int* dense_nodes = ints + kHeader;
  const int* pivot = dense_nodes + nd;
  const int* block = pivot + nd;
  const int* l_node = block + 4 * nb;
  const double* factor = reals;
  const double* inverse = factor + nd * nd;
  const double* l_value = inverse + 3 * nb;
  // Forward: D's right-hand side loses L r_p of every block (the blocks are independent).
  for (size_t b = 0; b < nb; ++b) {
    const int* blk = block + 4 * b;
    const double r0 = rhs[blk[0]], r1 = blk[1] >= 0 ? rhs[blk[1]] : 0.0;
    const size_t first = static_cast<size_t>(blk[2]), count = static_cast<size_t>(blk[3]);
    for (size_t e = first; e < first + count; ++e)
      rhs[dense_nodes[l_node[e]]] -= l_value[2 * e] * r0 + l_value[2 * e + 1] * r1;
  }
  for (size_t i = 0; i < nd; ++i) work[i] = rhs[dense_nodes[i]];
  bunch_kaufman_solve(factor, static_cast<int>(nd), pivot, work);
  for (size_t i = 0; i < nd; ++i) rhs[dense_nodes[i]] = work[i];
  // Backward: z_p = P^-1 r_p - L^T z_D.
  for (size_t b = 0; b < nb; ++b) {
    const int* blk = block + 4 * b;
    const double* inv = inverse + 3 * b;
    const double r0 = rhs[blk[0]], r1 = blk[1] >= 0 ? rhs[blk[1]] : 0.0;
    double z0 = inv[0] * r0 + inv[1] * r1, z1 = inv[1] * r0 + inv[2] * r1;
    const size_t first = static_cast<size_t>(blk[2]), count = static_cast<size_t>(blk[3]);
    for (size_t e = first; e < first + count; ++e) {
      const double x = work[l_node[e]];
      z0 -= l_value[2 * e] * x;
      z1 -= l_value[2 * e + 1] * x;
    }
    rhs[blk[0]] = z0;
    if (blk[1] >= 0) rhs[blk[1]] = z1;
  }
}

bool bunch_kaufman(double* a, int n, int* pivot, int& negative) {
  const size_t ld = static_cast<size_t>(n);
  auto at = [&](int i, int j) -> double& {
    return a[static_cast<size_t>(i) + static_cast<size_t>(j) * ld];
  };
  const double alpha = (1.0 + std::sqrt(17.0)) / 8.0;
  negative = 0;
  bool regular = true;
  int k = 0;
  while (k < n) {
    int kstep = 1, kp = k, imax = k;
    const double absakk = std::abs(at(k, k));
    double colmax = 0.0;
    bool finite = std::isfinite(absakk);
    for (int i = k + 1; i < n; ++i) {
      finite = finite && std::isfinite(at(i, k));
      if (std::abs(at(i, k)) > colmax) colmax = std::abs(at(i, k)), imax = i;
    }
    if (!finite || !(std::max(absakk, colmax) > 0.0)) {  // a zero column, or not finite
      regular = false;
      pivot[k] = k;
      ++k;
      continue;
    }
    if (absakk < alpha * colmax) {
      double rowmax = 0.0;
      for (int j = k; j < imax; ++j) rowmax = std::max(rowmax, std::abs(at(imax, j)));
      for (int j = imax + 1; j < n; ++j) rowmax = std::max(rowmax, std::abs(at(j, imax)));
      if (absakk >= alpha * colmax * (colmax / rowmax))
        kp = k;
      else if (std::abs(at(imax, imax)) >= alpha * rowmax)
        kp = imax;
      else
        kp = imax, kstep = 2;
    }
    const int kk = k + kstep - 1;
    if (kp != kk) {  // rows and columns kk and kp of the trailing matrix
      for (int i = kp + 1; i < n; ++i) std::swap(at(i, kk), at(i, kp));
      for (int j = kk + 1; j < kp; ++j) std::swap(at(j, kk), at(kp, j));
      std::swap(at(kk, kk), at(kp, kp));
      if (kstep == 2) std::swap(at(k + 1, k), at(kp, k));
    }
    if (kstep == 1) {
      const double d = at(k, k), r = 1.0 / d;
      if (d < 0.0) ++negative;
      for (int j = k + 1; j < n; ++j) {
        const double t = r * at(j, k);
        if (t == 0.0) continue;
        for (int i = j; i < n; ++i) at(i, j) -= at(i, k) * t;
      }
      for (int i = k + 1; i < n; ++i) at(i, k) *= r;
      pivot[k] = kp;
    } else {
      const double a11 = at(k, k), a21 = at(k + 1, k), a22 = at(k + 1, k + 1);
      const double det = a11 * a22 - a21 * a21;
      if (!(det != 0.0) || !std::isfinite(det)) regular = false;
      negative += det < 0.0 ? 1 : (a11 < 0.0 ? 2 : 0);
      // dsytf2's form of (A(j, k), A(j, k + 1)) D^-1, scaled by a21 for accuracy.
      const double d11 = a22 / a21, d22 = a11 / a21, t = 1.0 / (d11 * d22 - 1.0), d21 = t / a21;
      for (int j = k + 2; j < n; ++j) {
        const double wk = d21 * (d11 * at(j, k) - at(j, k + 1)),
                     wk1 = d21 * (d22 * at(j, k + 1) - at(j, k));
        for (int i = j; i < n; ++i) at(i, j) -= at(i, k) * wk + at(i, k + 1) * wk1;
        at(j, k) = wk;
        at(j, k + 1) = wk1;
      }
      pivot[k] = pivot[k + 1] = -(kp + 1);
    }
    k += kstep;
  }
  return regular;
}

void bunch_kaufman_solve(const double* a, int n, const int* pivot, double* b) {
  const size_t ld = static_cast<size_t>(n);
  auto at = [&](int i, int j) { return a[static_cast<size_t>(i) + static_cast<size_t>(j) * ld]; };
  for (int k = 0; k < n;) {  // L D y = P b
    if (pivot[k] >= 0) {
      if (pivot[k] != k) std::swap(b[k], b[pivot[k]]);
      for (int i = k + 1; i < n; ++i) b[i] -= at(i, k) * b[k];
      b[k] /= at(k, k);
      ++k;
    } else {
      const int kp = -pivot[k] - 1;
      if (kp != k + 1) std::swap(b[k + 1], b[kp]);
      for (int i = k + 2; i < n; ++i) b[i] -= at(i, k) * b[k] + at(i, k + 1) * b[k + 1];
      const double a21 = at(k + 1, k), a11 = at(k, k) / a21, a22 = at(k + 1, k + 1) / a21;
      const double denom = a11 * a22 - 1.0, b1 = b[k] / a21, b2 = b[k + 1] / a21;
      b[k] = (a22 * b1 - b2) / denom;
      b[k + 1] = (a11 * b2 - b1) / denom;
      k += 2;
    }
  }
  for (int k = n - 1; k >= 0;) {  // L^T P x = y
    if (pivot[k] >= 0) {
      for (int i = k + 1; i < n; ++i) b[k] -= at(i, k) * b[i];
      if (pivot[k] != k) std::swap(b[k], b[pivot[k]]);
      --k;
    } else {
      for (int i = k + 1; i < n; ++i) {
        b[k] -= at(i, k) * b[i];
        b[k - 1] -= at(i, k - 1) * b[i];
      }
      const int kp = -pivot[k] - 1;
      if (kp != k) std::swap(b[k], b[kp]);
      k -= 2;
    }
  }
}

}  // namespace safemotion::planner
