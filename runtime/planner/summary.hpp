// The few lines `safeplan plan` prints for a person: the method, the duration, the cost, the
// solver's iterations and time, whether the plan is certified, and the worst certificate margin
// with the constraint and interval it belongs to.
#pragma once

#include <string>

#include "runtime/planner/plan.hpp"

namespace safemotion::planner {

std::string plan_summary(const Problem& problem, const PlanResult& result);

}  // namespace safemotion::planner
