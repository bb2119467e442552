// The only file that includes SUNDIALS. Written for SUNDIALS 6.4.1 (Debian 12); the 7.x
// differences (SUNContext_Create's communicator, the error-handler stack) are switched here.

#include "design/ode/cvode_solver.h"

#include <cvode/cvode.h>
#include <fmt/format.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_types.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <optional>
#include <string>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <type_traits>

namespace chute::design {

namespace {

static_assert(std::is_same_v<sunrealtype, double>, "chute needs SUNDIALS built with double");

struct ContextDeleter {
  void operator()(SUNContext ctx) const { SUNContext_Free(&ctx); }
};
struct VectorDeleter {
  void operator()(N_Vector v) const { N_VDestroy(v); }
};
struct MatrixDeleter {
  void operator()(SUNMatrix m) const { SUNMatDestroy(m); }
};
struct LinearSolverDeleter {
  void operator()(SUNLinearSolver ls) const { SUNLinSolFree(ls); }
};
struct CvodeMemDeleter {
  void operator()(void* mem) const { CVodeFree(&mem); }
};

// The flag's name; CVodeGet*ReturnFlagName return malloc'd strings.
std::string flag_name(char* name) {
  std::string s = name ? name : "unknown flag";
  std::free(name); // NOLINT(cppcoreguidelines-no-malloc): SUNDIALS allocated it with malloc
  return s;
}

} // namespace

struct CvodeSolver::Impl {
  std::size_t n = 0;
  Rhs rhs;
  Options options;
  // Declared in construction order; destroyed in reverse (CVODE memory first, context last).
  std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextDeleter> ctx;
  std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter> y;
  std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixDeleter> A;
  std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, LinearSolverDeleter> ls;
  std::unique_ptr<void, CvodeMemDeleter> mem;

  std::span<const Event> events; ///< during integrate()
  std::exception_ptr pending;    ///< set by a trampoline, rethrown after CVode() returns
  std::string last_message;      ///< CVODE's last error message, or a trampoline's note

  double* data() const { return N_VGetArrayPointer(y.get()); }

  void check(int flag, const char* function) const {
    if (flag >= 0)
      return;
    throw InternalError(fmt::format("CVODE: {} failed with {} ({}){}", function,
                                    flag_name(CVodeGetReturnFlagName(flag)), flag,
                                    last_message.empty() ? "" : ": " + last_message));
  }
  static void check_ls(int flag, const char* function) {
    if (flag >= 0)
      return;
    throw InternalError(fmt::format("CVODE: {} failed with {} ({})", function,
                                    flag_name(CVodeGetLinReturnFlagName(flag)), flag));
  }
  template <class T> T* check_ptr(T* p, const char* function) const {
    if (!p)
      throw InternalError(fmt::format("CVODE: {} returned null (out of memory?)", function));
    return p;
  }
};

namespace {

using Impl = CvodeSolver::Impl;

std::span<const double> view(N_Vector v, std::size_t n) {
  return {N_VGetArrayPointer(v), n};
}
std::span<double> view_mut(N_Vector v, std::size_t n) {
  return {N_VGetArrayPointer(v), n};
}

// Exceptions never cross these C frames.
int rhs_trampoline(sunrealtype t, N_Vector y, N_Vector ydot, void* user_data) {
  auto* impl = static_cast<Impl*>(user_data);
  try {
    const auto dydt = view_mut(ydot, impl->n);
    impl->rhs(t, view(y, impl->n), dydt);
    if (!std::all_of(dydt.begin(), dydt.end(), [](double d) { return std::isfinite(d); })) {
      impl->last_message = fmt::format("the right-hand side is not finite at t = {:.9g}", t);
      return 1; // let CVODE try a smaller step
    }
    return 0;
  } catch (const RecoverableError& e) {
    impl->pending = std::current_exception();
    impl->last_message = e.what();
    return 1;
  } catch (...) {
    impl->pending = std::current_exception();
    return -1;
  }
}

int root_trampoline(sunrealtype t, N_Vector y, sunrealtype* gout, void* user_data) {
  auto* impl = static_cast<Impl*>(user_data);
  try {
    const auto yv = view(y, impl->n);
    for (std::size_t i = 0; i < impl->events.size(); ++i) {
      const double g = impl->events[i].g(t, yv);
      if (!std::isfinite(g))
        throw InternalError(fmt::format("event {} is not finite at t = {:.9g}", i, t));
      gout[i] = g;
    }
    return 0;
  } catch (...) {
    // A root function cannot ask for a retry: every failure is fatal.
    impl->pending = std::current_exception();
    return -1;
  }
}

#if SUNDIALS_VERSION_MAJOR >= 7
void error_handler(int line, const char* function, const char* file, const char* msg,
                   SUNErrCode code, void* user_data, SUNContext) {
  (void)line;
  (void)file;
  (void)code;
  static_cast<Impl*>(user_data)->last_message = fmt::format("{}: {}", function, msg);
}
#else
void error_handler(int error_code, const char* module, const char* function, char* msg,
                   void* user_data) {
  if (error_code >= 0)
    return; // warnings (CV_WARNING) are not errors; the caller sees the outcome instead
  (void)module;
  static_cast<Impl*>(user_data)->last_message = fmt::format("{}: {}", function, msg);
}
#endif

int direction_flag(CvodeSolver::Event::Direction d) {
  switch (d) {
  case CvodeSolver::Event::Direction::increasing:
    return 1;
  case CvodeSolver::Event::Direction::decreasing:
    return -1;
  case CvodeSolver::Event::Direction::any:
    return 0;
  }
  return 0;
}

} // namespace

CvodeSolver::CvodeSolver(std::size_t n, Rhs rhs, Options options)
    : impl_(std::make_unique<Impl>()) {
  CHUTE_REQUIRE(n >= 1, "CvodeSolver needs at least one equation");
  CHUTE_REQUIRE(static_cast<bool>(rhs), "CvodeSolver needs a right-hand side");
  CHUTE_REQUIRE(options.rtol > 0.0 && options.atol > 0.0, "tolerances must be positive");
  CHUTE_REQUIRE(options.max_steps > 0, "max_steps must be positive");
  CHUTE_REQUIRE(options.max_step >= 0.0 && options.initial_step >= 0.0,
                "max_step and initial_step must be >= 0");
  CHUTE_REQUIRE(!std::isnan(options.t_max), "t_max must not be NaN");
  Impl& m = *impl_;
  m.n = n;
  m.rhs = std::move(rhs);
  m.options = options;

  SUNContext ctx = nullptr;
#if SUNDIALS_VERSION_MAJOR >= 7
  const int cflag = SUNContext_Create(SUN_COMM_NULL, &ctx);
#else
  const int cflag = SUNContext_Create(nullptr, &ctx);
#endif
  if (cflag != 0 || !ctx)
    throw InternalError(fmt::format("CVODE: SUNContext_Create failed ({})", cflag));
  m.ctx.reset(ctx);
#if SUNDIALS_VERSION_MAJOR >= 7
  m.check(SUNContext_ClearErrHandlers(ctx), "SUNContext_ClearErrHandlers");
  m.check(SUNContext_PushErrHandler(ctx, error_handler, &m), "SUNContext_PushErrHandler");
#endif

  const auto len = static_cast<sunindextype>(n);
  m.y.reset(m.check_ptr(N_VNew_Serial(len, ctx), "N_VNew_Serial"));
  N_VConst(0.0, m.y.get());
  m.mem.reset(m.check_ptr(CVodeCreate(options.method == Method::bdf ? CV_BDF : CV_ADAMS, ctx),
                          "CVodeCreate"));
  void* mem = m.mem.get();
#if SUNDIALS_VERSION_MAJOR < 7
  m.check(CVodeSetErrHandlerFn(mem, error_handler, &m), "CVodeSetErrHandlerFn");
#endif
  m.check(CVodeSetUserData(mem, &m), "CVodeSetUserData");
  // Initialised once on a zero state (no rhs call); integrate() re-initialises every time.
  m.check(CVodeInit(mem, rhs_trampoline, 0.0, m.y.get()), "CVodeInit");
  m.check(CVodeSStolerances(mem, options.rtol, options.atol), "CVodeSStolerances");
  m.A.reset(m.check_ptr(SUNDenseMatrix(len, len, ctx), "SUNDenseMatrix"));
  m.ls.reset(m.check_ptr(SUNLinSol_Dense(m.y.get(), m.A.get(), ctx), "SUNLinSol_Dense"));
  Impl::check_ls(CVodeSetLinearSolver(mem, m.ls.get(), m.A.get()), "CVodeSetLinearSolver");
  m.check(CVodeSetMaxNumSteps(mem, options.max_steps), "CVodeSetMaxNumSteps");
  if (options.max_step > 0.0)
    m.check(CVodeSetMaxStep(mem, options.max_step), "CVodeSetMaxStep");
  m.check(CVodeSetNoInactiveRootWarn(mem), "CVodeSetNoInactiveRootWarn");
}

CvodeSolver::~CvodeSolver() = default;
CvodeSolver::CvodeSolver(CvodeSolver&&) noexcept = default;
CvodeSolver& CvodeSolver::operator=(CvodeSolver&&) noexcept = default;

std::size_t CvodeSolver::size() const {
  return impl_->n;
}
const CvodeSolver::Options& CvodeSolver::options() const {
  return impl_->options;
}

CvodeSolver::Outcome CvodeSolver::integrate(double t0, std::span<double> y, double t_end,
                                            std::span<const Event> events, const Observer& observer,
                                            double output_interval) {
  CHUTE_REQUIRE(impl_, "CvodeSolver used after a move");
  Impl& m = *impl_;
  CHUTE_REQUIRE(y.size() == m.n, "state size differs from the solver's");
  CHUTE_REQUIRE(std::isfinite(t0), "t0 must be finite");
  CHUTE_REQUIRE(t_end > t0, "t_end must lie beyond t0");
  CHUTE_REQUIRE(std::isfinite(output_interval) && output_interval >= 0.0,
                "output_interval must be finite and >= 0");
  CHUTE_REQUIRE(std::all_of(y.begin(), y.end(), [](double v) { return std::isfinite(v); }),
                "initial state must be finite");
  for (const auto& e : events)
    CHUTE_REQUIRE(static_cast<bool>(e.g), "every event needs a root function");
  const bool capped = m.options.t_max < t_end;
  const double t_stop = capped ? m.options.t_max : t_end;
  CHUTE_REQUIRE(std::isfinite(t_stop) && t_stop > t0,
                "t_end or Options::t_max must be finite and beyond t0");

  void* mem = m.mem.get();
  std::copy(y.begin(), y.end(), m.data());
  m.last_message.clear();
  m.pending = nullptr;
  m.check(CVodeReInit(mem, t0, m.y.get()), "CVodeReInit");
  if (m.options.initial_step > 0.0)
    m.check(CVodeSetInitStep(mem, m.options.initial_step), "CVodeSetInitStep");
  m.check(CVodeSetStopTime(mem, t_stop), "CVodeSetStopTime");
  m.events = events;
  struct ClearEvents { // the span must not outlive this call, however it ends
    Impl& impl;
    ~ClearEvents() { impl.events = {}; }
  } clear_events{m};
  const int n_events = static_cast<int>(events.size());
  std::vector<int> dirs;
  for (const auto& e : events)
    dirs.push_back(direction_flag(e.direction));
  const auto init_roots = [&] {
    m.check(CVodeRootInit(mem, n_events, n_events > 0 ? root_trampoline : nullptr),
            "CVodeRootInit");
    if (n_events > 0)
      m.check(CVodeSetRootDirection(mem, dirs.data()), "CVodeSetRootDirection");
  };
  init_roots();

  const auto state = [&] { return std::span<const double>(m.data(), m.n); };
  if (observer)
    observer(t0, state());

  Outcome out;
  std::vector<int> roots(events.size(), 0);
  const bool fixed_outputs = output_interval > 0.0;
  // Step by step only when someone watches every step; otherwise straight to the next output.
  const bool one_step = !fixed_outputs && static_cast<bool>(observer);
  long k = 1; // next output index
  sunrealtype t_ret = t0;
  // The state at the last root carried through: CVODE refuses to go on when a root function
  // stays exactly zero just past it (a path grazing an event's line), and a restart there, which
  // takes a root function zero at its start as inactive, goes on instead.
  std::optional<std::vector<double>> at_root;
  sunrealtype t_root = t0;
  for (;;) {
    double tout = t_stop;
    if (fixed_outputs) {
      tout = t0 + static_cast<double>(k) * output_interval;
      if (tout > t_stop - 1e-9 * output_interval)
        tout = t_stop; // no sliver of an interval before the end
    }
    const int flag = CVode(mem, tout, m.y.get(), &t_ret, one_step ? CV_ONE_STEP : CV_NORMAL);
    if (flag == CV_ILL_INPUT && at_root && !m.pending) {
      std::copy(at_root->begin(), at_root->end(), m.data());
      at_root.reset();
      t_ret = t_root;
      m.check(CVodeReInit(mem, t_root, m.y.get()), "CVodeReInit");
      m.check(CVodeSetStopTime(mem, t_stop), "CVodeSetStopTime");
      init_roots();
      continue;
    }
    at_root.reset();
    if (flag < 0) {
      if (m.pending)
        std::rethrow_exception(m.pending);
      m.check(flag, "CVode");
    }
    m.pending = nullptr; // a recoverable failure that CVODE overcame
    // max_steps bounds the whole call, also when CVode() is called once per step or per output.
    long steps = 0;
    m.check(CVodeGetNumSteps(mem, &steps), "CVodeGetNumSteps");
    if (steps > m.options.max_steps)
      throw InternalError(fmt::format(
          "CVODE: CVode failed with CV_TOO_MUCH_WORK: more than max_steps = {} internal steps "
          "between t = {:.9g} and t = {:.9g} (reached t = {:.9g})",
          m.options.max_steps, t0, t_stop, t_ret));
    if (flag == CV_ROOT_RETURN) {
      m.check(CVodeGetRootInfo(mem, roots.data()), "CVodeGetRootInfo");
      for (std::size_t i = 0; i < events.size(); ++i)
        if (roots[i] != 0 && (!events[i].stop_if || events[i].stop_if(t_ret, state())))
          out.fired.push_back(i);
      if (!out.fired.empty()) {
        out.status = Outcome::Status::event;
        out.event = out.fired.front();
        break;
      }
      if (one_step)
        observer(t_ret, state());
      at_root.emplace(m.data(), m.data() + m.n);
      t_root = t_ret;
      continue; // non-terminal at this root: carry on through it
    }
    if (flag == CV_TSTOP_RETURN || t_ret >= t_stop) {
      out.status = capped ? Outcome::Status::t_max_reached : Outcome::Status::end_reached;
      t_ret = t_stop;
      break;
    }
    if (observer)
      observer(t_ret, state());
    if (fixed_outputs)
      ++k;
  }
  out.t = t_ret;
  if (observer)
    observer(out.t, state());
  std::copy(m.data(), m.data() + m.n, y.begin());
  m.check(CVodeGetNumSteps(mem, &out.steps), "CVodeGetNumSteps");
  m.check(CVodeGetNumRhsEvals(mem, &out.rhs_evaluations), "CVodeGetNumRhsEvals");
  return out;
}

const char* name_of(CvodeSolver::Outcome::Status s) {
  switch (s) {
  case CvodeSolver::Outcome::Status::end_reached:
    return "end_reached";
  case CvodeSolver::Outcome::Status::t_max_reached:
    return "t_max_reached";
  case CvodeSolver::Outcome::Status::event:
    return "event";
  }
  return "?";
}

} // namespace chute::design
