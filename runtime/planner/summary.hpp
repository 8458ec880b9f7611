// The few lines `safeplan plan` prints for a person: the method, the duration, the cost, the
// solver's iterations and time, whether the plan is certified, the worst certificate margin with
// the constraint and interval it belongs to, and the dense check (for a violation: the worst one,
// its value, limit and instant). "Worst" compares margins relative to max(1, |limit|), so rows in
// rad, N m, m and N share one scale.
#pragma once

#include <string>

#include "runtime/planner/plan.hpp"

namespace safemotion::planner {

std::string plan_summary(const Problem& problem, const PlanResult& result);

}  // namespace safemotion::planner
