// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/orchestration/planning_request.h"

#include <cmath>
#include <stdexcept>

#include "../common/format.h"
#include "mcdpr/planning/greedy_planner.h"

namespace mcdpr {

std::string ToString(PlannerKind kind) {
  return kind == PlannerKind::kGreedy ? "greedy" : "transcription";
}

std::optional<PlannerKind> PlannerKindOf(std::string_view name) {
  if (name == "transcription") return PlannerKind::kTranscription;
  if (name == "greedy") return PlannerKind::kGreedy;
  return std::nullopt;
}

std::optional<Formulation> FormulationOf(std::string_view name) {
  if (name == "drive") return Formulation::kDrive;
  if (name == "paper") return Formulation::kPaper;
  return std::nullopt;
}

ValidationIssues PlanningRequest::Validate() const {
  using L = RequestLimits;
  ValidationIssues out;
  const auto in = [&](double v, double lo, double hi, const char* path, const std::string& range) {
    if (!(std::isfinite(v) && v >= lo && v <= hi))
      out.push_back({path, detail::FormatNumber(v) + " is out of range (" + range + ")"});
  };
  const SolverOptions& s = options.solver;
  in(options.starts, 0, L::kMaxStarts, "starts",
     "0 (the formulation's) .. " + std::to_string(L::kMaxStarts));
  in(options.threads, 0, L::kMaxThreads, "threads",
     "0 (the cores) .. " + std::to_string(L::kMaxThreads));
  in(sample_rate, L::kMinRate, L::kMaxRate, "sample_rate",
     detail::FormatNumber(L::kMinRate) + " .. " + detail::FormatNumber(L::kMaxRate) + " Hz");
  in(max_repairs, 0, L::kMaxRepairs, "max_repairs", "0 .. " + std::to_string(L::kMaxRepairs));
  in(max_refinements, 0, L::kMaxRefinements, "max_refinements",
     "0 .. " + std::to_string(L::kMaxRefinements));
  in(s.max_iterations, 0, L::kMaxIterations, "solver.max_iterations",
     "0 .. " + std::to_string(L::kMaxIterations));
  in(s.time_limit_s, 0, HUGE_VAL, "solver.time_limit_s", ">= 0 s");
  if (!(std::isfinite(s.tolerance) && s.tolerance > 0))
    out.push_back({"solver.tolerance", detail::FormatNumber(s.tolerance) + " is not > 0"});
  for (ValidationIssue& issue : s.Validate()) {
    const std::string path = "solver." + issue.path;
    bool named = false;
    for (const ValidationIssue& o : out) named = named || o.path == path;
    if (!named) out.push_back({path, std::move(issue.message)});
  }
  return out;
}

std::unique_ptr<Planner> MakePlanner(const PlanningRequest& request, NlpSolver solver) {
  if (request.planner == PlannerKind::kGreedy) return std::make_unique<GreedyPlanner>();
  return std::make_unique<TranscriptionPlanner>(std::move(solver), request.formulation);
}

MotionPlan PlanMotion(const Planner& planner, const PlanningRequest& request,
                      const RobotModel& model) {
  if (const ValidationIssues bad = request.Validate(); !bad.empty())
    throw std::invalid_argument("planning request: " + FirstIssue(bad));
  return PlanMotion(planner, model, request.options, request.sample_rate, request.max_refinements,
                    request.max_repairs);
}

}  // namespace mcdpr
