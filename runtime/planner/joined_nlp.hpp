// Several PlannerNlps solved as one program whose variables they share (a walk's step and its
// mirror image on the other sole, docs/WALK.md): each part's variables are entries of the joined
// vector Y, possibly negated, x_part[k] = sign[k] * Y[index[k]]. The rows are every part's, in
// part order (a part may leave its equalities out); the cost is the weighted sum of the parts'
// costs. The map is a signed selection, so the joined Jacobian is each part's with its columns
// renamed and signed: exact, with no new nonzeros.
#pragma once

#include <vector>

#include "runtime/planner/nlp.hpp"
#include "runtime/planner/solver_nlp.hpp"

namespace safemotion::planner {

struct JoinedPart {
  PlannerNlp* nlp = nullptr;
  std::vector<int> index;    // per variable of the part: its entry in Y
  std::vector<double> sign;  // +1 or -1 per variable
  double cost_weight = 1.0;  // 0: the part adds rows only
  bool equalities = true;    // false: its equality rows are left out
};

class JoinedNlp : public SolverNlp {
 public:
  /// Throws InternalError when a map does not fit its part (sizes, an index outside Y, a sign
  /// other than +-1, two variables of one part on one entry of Y) or an entry of Y is in no part.
  JoinedNlp(int num_variables, std::vector<JoinedPart> parts);

  int num_variables() const override { return n_; }
  int num_constraints() const override { return static_cast<int>(lo_.size()); }
  void variable_bounds(std::vector<double>& lo, std::vector<double>& hi) const override;
  void constraint_bounds(std::vector<double>& lo, std::vector<double>& hi) const override;
  bool cost(const double* y, double& value, double* gradient) override;
  bool constraints(const double* y, double* g) override;
  const std::vector<std::pair<int, int>>& jacobian_structure() const override { return structure_; }
  bool jacobian_values(const double* y, double* values) override;
  /// Every part slowed by FACTOR; false when a joined variable is a duration of one part and
  /// not of another (the parts would not agree on its slowed value).
  bool slowed(const double* y, double factor, std::vector<double>& out) const override;
  /// Every part's negated pairs, on the joined rows.
  std::vector<int> negated_rows() const override;

  /// Part P's variables at Y.
  std::vector<double> part_variables(size_t p, const double* y) const;
  /// Where part P's rows begin among the joined rows, and how many it has there.
  int row_offset(size_t p) const { return offsets_[p]; }
  int rows_of(size_t p) const;

 private:
  int first_row(size_t p) const;  // the part's first row kept (its equalities come first)

  int n_;
  std::vector<JoinedPart> parts_;
  std::vector<int> offsets_;
  std::vector<double> lo_, hi_;
  std::vector<std::pair<int, int>> structure_;
  std::vector<size_t> entries_;  // per part: where its Jacobian values begin in structure_
  std::vector<std::vector<size_t>> kept_;  // per part: its structural entries that are kept
  std::vector<double> scratch_x_, scratch_g_, scratch_v_;
};

}  // namespace safemotion::planner
