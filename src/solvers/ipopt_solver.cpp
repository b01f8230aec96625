// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/solvers/ipopt_solver.h"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <optional>

#include "ipopt_memory.h"
#include "ipopt_timers.h"
#include "ldl_kkt_solver.h"

namespace mcdpr {
namespace {

using Clock = std::chrono::steady_clock;
using Ipopt::Index;
using Ipopt::Number;

class ProblemAdapter : public Ipopt::TNLP {
 public:
  ProblemAdapter(const nlp::Problem& problem, const SolverOptions& options, SolverResult& result)
      : problem_(problem), options_(options), result_(result), start_(Clock::now()) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_hess,
                    IndexStyleEnum& style) override {
    n = problem_.num_variables();
    m = problem_.num_constraints();
    nnz_jac = problem_.JacobianNonzeros();
    nnz_hess = problem_.HessianNonzeros();
    style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    problem_.VariableBounds(std::span(x_l, n), std::span(x_u, n));
    problem_.ConstraintBounds(std::span(g_l, m), std::span(g_u, m));
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_l, Number* z_u,
                          Index m, bool init_lambda, Number* lambda) override {
    if (init_x) std::copy_n(problem_.initial_point().begin(), n, x);
    const Multipliers& warm = options_.warm_multipliers;
    if (init_z || init_lambda) {
      if (!warm.Fit(n, m)) return false;  // Configure asks for them only when they fit
      if (init_z) std::copy(warm.lower.begin(), warm.lower.end(), z_l);
      if (init_z) std::copy(warm.upper.begin(), warm.upper.end(), z_u);
      if (init_lambda) std::copy(warm.constraints.begin(), warm.constraints.end(), lambda);
    }
    return true;
  }

  bool eval_f(Index n, const Number* x, bool, Number& f) override {
    StopIfAsked();
    f = problem_.Objective(std::span(x, n));
    return std::isfinite(f);
  }

  bool eval_grad_f(Index n, const Number* x, bool, Number* grad) override {
    StopIfAsked();
    problem_.ObjectiveGradient(std::span(x, n), std::span(grad, n));
    return AllFinite(grad, n);
  }

  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    StopIfAsked();
    problem_.Constraints(std::span(x, n), std::span(g, m));
    return AllFinite(g, m);
  }

  bool eval_jac_g(Index n, const Number* x, bool, Index, Index nnz, Index* rows, Index* cols,
                  Number* values) override {
    if (values == nullptr) {
      problem_.JacobianStructure(std::span(rows, nnz), std::span(cols, nnz));
      return true;
    }
    StopIfAsked();
    problem_.JacobianValues(std::span(x, n), std::span(values, nnz));
    // IPOPT evaluates the Jacobian at each accepted iterate (and there only) before it reports the
    // iteration: the point the iteration callback hands on.
    iterate_.assign(x, x + n);
    return AllFinite(values, nnz);
  }

  bool eval_h(Index n, const Number* x, bool, Number obj_factor, Index m, const Number* lambda,
              bool, Index nnz, Index* rows, Index* cols, Number* values) override {
    if (values == nullptr) {
      problem_.HessianStructure(std::span(rows, nnz), std::span(cols, nnz));
      return true;
    }
    StopIfAsked();
    problem_.HessianValues(std::span(x, n), obj_factor, std::span(lambda, m),
                           std::span(values, nnz));
    return AllFinite(values, nnz);
  }

  bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number obj_value, Number inf_pr,
                             Number inf_du, Number, Number, Number, Number, Number, Index,
                             const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
    if (options_.time_limit_s > 0 && elapsed > options_.time_limit_s) {
      timed_out_ = true;
      return false;
    }
    if (options_.on_iteration &&
        !options_.on_iteration(IterationInfo{iter, obj_value, inf_pr, inf_du, elapsed, iterate_})) {
      interrupted_ = true;
      return false;
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number* z_l,
                         const Number* z_u, Index m, const Number*, const Number* lambda,
                         Number obj_value, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    if (x != nullptr) result_.x.assign(x, x + n);
    if (x != nullptr && z_l != nullptr && z_u != nullptr && lambda != nullptr) {
      result_.multipliers = {std::vector<double>(z_l, z_l + n), std::vector<double>(z_u, z_u + n),
                             std::vector<double>(lambda, lambda + m), problem_.Shape()};
    }
    result_.objective = obj_value;
  }

  bool timed_out() const { return timed_out_; }
  bool interrupted() const { return interrupted_; }

 private:
  // Thrown out of an evaluation to stop the solve between iterations' callbacks: IPOPT catches
  // it and returns NonIpopt_Exception_Thrown, which SolveOnce reads with interrupted(). IPOPT
  // 3.11 then loses the evaluation's work array (kilobytes, once per stop: tests/lsan.supp), so
  // the time limit, which a replanner meets at every late replan, stays at the iterations.
  struct Stop {};

  void StopIfAsked() {
    if (options_.keep_going && !options_.keep_going()) {
      interrupted_ = true;
      throw Stop{};
    }
  }

  static bool AllFinite(const Number* v, Index n) {
    for (Index i = 0; i < n; ++i) {
      if (!std::isfinite(v[i])) return false;
    }
    return true;
  }

  const nlp::Problem& problem_;
  const SolverOptions& options_;
  SolverResult& result_;
  Clock::time_point start_;
  bool timed_out_ = false;
  bool interrupted_ = false;
  std::vector<double> iterate_;  // the last point the Jacobian was evaluated at
};

std::string ReturnName(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded:
      return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level:
      return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected:
      return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates:
      return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop:
      return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found:
      return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed:
      return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation:
      return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded:
      return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition:
      return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option:
      return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected:
      return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception:
      return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown:
      return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory:
      return "Insufficient_Memory";
    case Ipopt::Internal_Error:
      return "Internal_Error";
  }
  return "Unknown_Status";
}

// The value the caller gave an IPOPT option (the last one, as IPOPT takes it), if any.
std::optional<std::string> OptionValue(const SolverOptions& options, const std::string& name) {
  std::optional<std::string> value;
  for (const auto& [key, v] : options.extra) {
    if (key == name) value = v;
  }
  return value;
}

bool HasOption(const SolverOptions& options, const std::string& name) {
  return OptionValue(options, name).has_value();
}

// LDL unless the caller picks IPOPT's linear solver, or changes how IPOPT removes fixed
// variables (which changes the KKT blocks the LDL ordering relies on).
bool UsesLdl(const SolverOptions& options) {
  return !HasOption(options, "linear_solver") && !HasOption(options, "fixed_variable_treatment");
}

// The blocks of the KKT systems IPOPT will factor: fixed variables are removed (IPOPT's
// fixed_variable_treatment=make_parameter), rows with equal bounds are equalities.
detail::KktBlocks BlocksOf(const nlp::Problem& problem) {
  detail::KktBlocks blocks;
  for (const nlp::VariableSet& set : problem.variable_sets()) {
    for (int i = 0; i < set.size(); ++i) blocks.free_variables += set.lower()[i] != set.upper()[i];
  }
  std::vector<double> g_lo(problem.num_constraints()), g_hi(problem.num_constraints());
  problem.ConstraintBounds(g_lo, g_hi);
  for (std::size_t r = 0; r < g_lo.size(); ++r) {
    (g_lo[r] == g_hi[r] ? blocks.equalities : blocks.inequalities) += 1;
  }
  return blocks;
}

// Debian's IPOPT calls the sequential MUMPS, whose MPI stand-in and Fortran module state are
// shared by the whole process: two MUMPS instances alive at once on different threads crashed
// (SIGSEGV, or MPI_ABORT). Every solve that may create one takes this turn first, from creating
// the IPOPT application to destroying it. LDL solves, the default, run side by side.
std::mutex& MumpsTurn() {
  static std::mutex turn;
  return turn;
}

// Applies the options; returns what IPOPT rejected, or "" when all were taken. `warm_start`:
// the solve starts from options.warm_multipliers.
std::string Configure(Ipopt::IpoptApplication& app, const SolverOptions& options,
                      bool warm_start = false) {
  // IPOPT reports rejected options on its console journal; mcdpr reports them itself.
  if (options.print_level == 0) app.Jnlst()->DeleteAllJournals();
  Ipopt::OptionsList& o = *app.Options();
  o.SetIntegerValue("print_level", options.print_level);
  o.SetStringValue("sb", "yes");  // no banner
  o.SetNumericValue("tol", options.tolerance);
  o.SetNumericValue("constr_viol_tol", options.constraint_tolerance);
  o.SetIntegerValue("max_iter", options.max_iterations);
  o.SetStringValue("mu_strategy", "adaptive");
  if (UsesLdl(options)) {
    // The sparse LDL' of ldl_kkt_solver.h behind IPOPT's MA27 interface: about ten times
    // faster than MUMPS on the planner's KKT systems (docs/benchmarks.md). Its workspace sizes
    // are exact, so IPOPT's safety factors of 5 would only waste memory.
    o.SetStringValue("linear_solver", "ma27");
    o.SetNumericValue("ma27_la_init_factor", 1.0);
    o.SetNumericValue("ma27_liw_init_factor", 1.0);
  }
  // Quasi-minimum-degree ordering: measured about 18 % faster than MUMPS's automatic choice on
  // the transcription's KKT systems (docs/benchmarks.md). A later `extra` entry overrides it.
  o.SetIntegerValue("mumps_pivot_order", 6);
  if (options.print_level >= 5) o.SetStringValue("print_timing_statistics", "yes");
  if (options.hessian == Hessian::kLimitedMemory) {
    o.SetStringValue("hessian_approximation", "limited-memory");
    // L-BFGS's low-rank update as 2 x history rows of the KKT system, factored with it, instead
    // of IPOPT's default of several extra back solves an iteration through Sherman-Morrison:
    // LDL orders those dense rows last. Scenario 1's drive plan: 0.15 s of back solves against
    // 0.6-0.87 s (docs/benchmarks.md).
    if (UsesLdl(options)) o.SetStringValue("limited_memory_aug_solver", "extended");
  }
  if (warm_start) {
    // The primal point and the multipliers of a nearby solve: start from both instead of
    // estimating the multipliers afresh.
    o.SetStringValue("warm_start_init_point", "yes");
    const double push = options.warm_start_push;
    o.SetNumericValue("warm_start_bound_push", push);
    o.SetNumericValue("warm_start_bound_frac", push);
    o.SetNumericValue("warm_start_slack_bound_push", push);
    o.SetNumericValue("warm_start_slack_bound_frac", push);
    o.SetNumericValue("warm_start_mult_bound_push", push);
  }
  for (const auto& [key, value] : options.extra) {
    // The value is read as the type IPOPT registered for the option, so that "60" is a number
    // for max_cpu_time and an integer for max_iter; an unknown option is rejected by IPOPT.
    const Ipopt::SmartPtr<const Ipopt::RegisteredOption> registered =
        app.RegOptions()->GetOption(key);
    char* end = nullptr;
    bool ok = false;
    if (IsValid(registered) && registered->Type() == Ipopt::OT_Integer) {
      const long as_int = std::strtol(value.c_str(), &end, 10);
      ok = !value.empty() && *end == '\0' && o.SetIntegerValue(key, static_cast<Index>(as_int));
    } else if (IsValid(registered) && registered->Type() == Ipopt::OT_Number) {
      const double as_num = std::strtod(value.c_str(), &end);
      ok = !value.empty() && *end == '\0' && o.SetNumericValue(key, as_num);
    } else {
      ok = o.SetStringValue(key, value);
    }
    if (!ok) return "IPOPT rejected the option " + key + "=" + value;
  }
  return "";
}

}  // namespace

namespace {

// IPOPT's error messages, kept instead of printed.
class ErrorJournal : public Ipopt::Journal {
 public:
  ErrorJournal() : Ipopt::Journal("mcdpr-errors", Ipopt::J_ERROR) {}
  const std::string& text() const { return text_; }

 protected:
  void PrintImpl(Ipopt::EJournalCategory, Ipopt::EJournalLevel, const char* str) override {
    text_ += str;
  }
  void PrintfImpl(Ipopt::EJournalCategory, Ipopt::EJournalLevel, const char* format,
                  va_list ap) override {
    char buffer[1024];
    std::vsnprintf(buffer, sizeof buffer, format, ap);
    text_ += buffer;
  }
  void FlushBufferImpl() override {}

 private:
  std::string text_;
};

// min (x - 1)^2, 0 <= x <= 2: a problem no option makes invalid, so that a probe solve fails only
// for an option IPOPT takes when it is set and refuses when it solves (linear_solver=ma27 without
// HSL, an output_file that cannot be written, user-scaling without scaling).
class ProbeProblem : public Ipopt::TNLP {
 public:
  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_hess,
                    IndexStyleEnum& style) override {
    n = 1, m = 0, nnz_jac = 0, nnz_hess = 1, style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index, Number* x_l, Number* x_u, Index, Number*, Number*) override {
    x_l[0] = 0, x_u[0] = 2;
    return true;
  }
  bool get_starting_point(Index, bool, Number* x, bool, Number*, Number*, Index, bool,
                          Number*) override {
    x[0] = 0.5;
    return true;
  }
  bool eval_f(Index, const Number* x, bool, Number& f) override {
    f = (x[0] - 1) * (x[0] - 1);
    return true;
  }
  bool eval_grad_f(Index, const Number* x, bool, Number* g) override {
    g[0] = 2 * (x[0] - 1);
    return true;
  }
  bool eval_g(Index, const Number*, bool, Index, Number*) override { return true; }
  bool eval_jac_g(Index, const Number*, bool, Index, Index, Index*, Index*, Number*) override {
    return true;
  }
  bool eval_h(Index, const Number*, bool, Number obj_factor, Index, const Number*, bool, Index,
              Index* rows, Index* cols, Number* values) override {
    if (values == nullptr) {
      rows[0] = cols[0] = 0;
    } else {
      values[0] = 2 * obj_factor;
    }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Index, const Number*, const Number*, const Number*,
                         Index, const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {}
};

}  // namespace

namespace {

// What IPOPT rejects of valid options, or "".
std::string IpoptRefusal(const SolverOptions& options) {
  SolverOptions quiet = options;
  quiet.print_level = 0;
  if (options.extra.empty()) {
    // mcdpr's own options alone: IPOPT takes them, and nothing needs a probe solve.
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
    return Configure(*app, quiet);
  }
  // The probe solves with MUMPS whatever the options: its turn before the application.
  const std::lock_guard mumps_turn(MumpsTurn());
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  if (const std::string bad = Configure(*app, quiet); !bad.empty()) return bad;
  // The probe's own linear solver is IPOPT's: LDL serves the planner's systems only.
  if (UsesLdl(options)) app->Options()->SetStringValue("linear_solver", "mumps");
  Ipopt::SmartPtr<ErrorJournal> errors = new ErrorJournal;
  errors->SetAllPrintLevels(Ipopt::J_ERROR);
  app->Jnlst()->AddJournal(Ipopt::GetRawPtr(errors));
  const auto refused = [&](const std::string& status) {
    std::string why = errors->text();
    while (!why.empty() && std::isspace(static_cast<unsigned char>(why.back()))) why.pop_back();
    while (!why.empty() && std::isspace(static_cast<unsigned char>(why.front()))) why.erase(0, 1);
    return "IPOPT refused the options when solving (" + status + ")" +
           (why.empty() ? std::string() : ": " + why);
  };
  if (app->Initialize("") != Ipopt::Solve_Succeeded) return refused("Initialize");
  Ipopt::SmartPtr<Ipopt::TNLP> probe = new ProbeProblem;
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(probe);
  switch (status) {
    case Ipopt::Invalid_Option:
    case Ipopt::Invalid_Problem_Definition:
    case Ipopt::Unrecoverable_Exception:
    case Ipopt::NonIpopt_Exception_Thrown:
    case Ipopt::Internal_Error:
      return refused(ReturnName(status));
    default:
      return "";
  }
}

}  // namespace

ValidationIssues ValidateIpoptOptions(const SolverOptions& options) {
  ValidationIssues out = options.Validate();
  if (out.empty()) {
    if (std::string refusal = IpoptRefusal(options); !refusal.empty())
      out.push_back({"ipopt_option", std::move(refusal)});
  }
  return out;
}

namespace {

// One IPOPT solve. With LDL, `trouble` receives why a factorization was refused, if one was.
SolverResult SolveOnce(const nlp::Problem& problem, const SolverOptions& options,
                       std::optional<std::string>& trouble) {
  SolverResult result;
  result.solver = "ipopt";
  if (const ValidationIssues invalid = options.Validate(); !invalid.empty()) {
    result.message = "invalid solver options: " + FirstIssue(invalid);
    return result;
  }
  const auto start = Clock::now();
  // Declared before the application, so that MUMPS's instance, which the application owns, is
  // terminated before the turn is given back.
  std::unique_lock<std::mutex> mumps_turn;
  const bool ldl_solve = UsesLdl(options);
  if (!ldl_solve) mumps_turn = std::unique_lock(MumpsTurn());
  detail::IpoptMemory* memory = detail::IpoptMemoryOf(options.memory.get());
  // An application that holds a MUMPS instance is not kept: it would be terminated later, outside
  // the turn.
  const bool reuse_app = memory != nullptr && options.print_level == 0 && ldl_solve;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
  if (reuse_app && IsValid(memory->app)) {
    app = memory->app;
    app->Options()->clear();
  } else {
    app = IpoptApplicationFactory();
  }
  const bool warm =
      options.warm_multipliers.Fit(problem.num_variables(), problem.num_constraints());
  if (const std::string bad = Configure(*app, options, warm); !bad.empty()) {
    result.message = bad;
    return result;
  }
  // No options file: IPOPT's Initialize() would read ipopt.opt from the working directory, so that
  // a file left there would change the plans; options come from SolverOptions alone.
  if (app->Initialize("") != Ipopt::Solve_Succeeded) {
    result.message = "IPOPT failed to initialise";
    return result;
  }
  Ipopt::SmartPtr<ProblemAdapter> adapter = new ProblemAdapter(problem, options, result);
  std::optional<detail::LdlSolveScope> ldl;
  if (ldl_solve) ldl.emplace(BlocksOf(problem));
  if (ldl && memory) ldl->Remember(memory->analyses);
  // IPOPT's own linear solver when not LDL: the caller's, else its default, MUMPS.
  result.linear_solver = ldl ? "ldl" : OptionValue(options, "linear_solver").value_or("mumps");
  std::optional<detail::SilencedTimersScope> silenced;
  if (!HasOption(options, "max_cpu_time")) silenced.emplace();
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(adapter);
  if (ldl) trouble = ldl->trouble();
  if (ldl && memory) memory->analyses = ldl->Recent(detail::IpoptMemory::kAnalyses);
  if (reuse_app) memory->app = app;
  result.wall_time_s = std::chrono::duration<double>(Clock::now() - start).count();
  result.message = ReturnName(status);
  if (Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics(); IsValid(stats)) {
    result.iterations = stats->IterationCount();
  }
  switch (status) {
    case Ipopt::Solve_Succeeded:
      result.status = SolverStatus::kSolved;
      break;
    case Ipopt::Solved_To_Acceptable_Level:
      result.status = SolverStatus::kAcceptable;
      break;
    case Ipopt::Infeasible_Problem_Detected:
      result.status = SolverStatus::kInfeasible;
      break;
    case Ipopt::Maximum_Iterations_Exceeded:
      result.status = SolverStatus::kIterationLimit;
      break;
    case Ipopt::Maximum_CpuTime_Exceeded:
      result.status = SolverStatus::kTimeLimit;
      break;
    case Ipopt::User_Requested_Stop:
    case Ipopt::NonIpopt_Exception_Thrown:
      if (status == Ipopt::NonIpopt_Exception_Thrown && !adapter->timed_out() &&
          !adapter->interrupted()) {
        result.status = SolverStatus::kFailed;
        break;
      }
      result.status = adapter->timed_out() ? SolverStatus::kTimeLimit : SolverStatus::kInterrupted;
      result.message = (adapter->timed_out() ? "time limit reached (" : "interrupted (") +
                       ReturnName(status) + ")";
      break;
    default:
      result.status = SolverStatus::kFailed;
      break;
  }
  return result;
}

}  // namespace

SolverResult SolveWithIpopt(const nlp::Problem& problem, const SolverOptions& options) {
  const auto start = Clock::now();
  std::optional<std::string> trouble;
  SolverResult result = SolveOnce(problem, options, trouble);
  // LDL does not pivot: where its factors cannot be trusted, or IPOPT could not step with them,
  // the solve is done again from the start with MUMPS, so that the result is MUMPS's own.
  if (!trouble && result.linear_solver == "ldl" && result.message == "Error_In_Step_Computation")
    trouble = "IPOPT could not compute a step with LDL's factors (Error_In_Step_Computation)";
  if (!trouble || result.status == SolverStatus::kInterrupted) return result;
  SolverOptions mumps = options;
  mumps.extra.emplace_back("linear_solver", "mumps");
  const double spent = std::chrono::duration<double>(Clock::now() - start).count();
  if (options.time_limit_s > 0) {
    if (spent >= options.time_limit_s) {
      result.status = SolverStatus::kTimeLimit;
      result.message = "time limit reached (LDL refused a system: " + *trouble + ")";
      return result;
    }
    mumps.time_limit_s = options.time_limit_s - spent;
  }
  std::optional<std::string> unused;
  result = SolveOnce(problem, mumps, unused);
  result.hand_over = *trouble;
  result.wall_time_s = std::chrono::duration<double>(Clock::now() - start).count();
  return result;
}

}  // namespace mcdpr
