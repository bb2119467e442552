#pragma once
// RAII wrapper of the SUNDIALS CVODE integrator (docs/models.md, "Numerics: the CVODE wrapper";
// after deal.II's wrappers). No SUNDIALS header is included here: the integrator state lives behind
// a pimpl in cvode_solver.cpp, the only file that sees SUNDIALS (6.x/7.x differences are kept
// there).
//
// Callbacks run inside C frames, so the trampolines catch every exception: a RecoverableError
// from the right-hand side makes CVODE retry with a smaller step; anything else stops the
// integration and is rethrown from integrate() once CVode() has returned.

#include "core/errors.h"

#include <cstddef>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <vector>

namespace chute::design {

/// Thrown by a right-hand side that cannot be evaluated at the trial state (a square root of a
/// negative energy, a thickness at zero speed) when a smaller step may avoid it. CVODE retries;
/// if it gives up, integrate() rethrows the last one.
class RecoverableError : public Error {
public:
  using Error::Error;
};

enum class CvodeMethod {
  adams, ///< Adams-Moulton, orders 1-12: non-stiff problems (the default)
  bdf,   ///< backward differentiation, orders 1-5: stiff problems (fine drag, d_p -> 0)
};

/// Settings of a CvodeSolver (CvodeSolver::Options).
struct CvodeOptions {
  double rtol = 1e-10;     ///< relative tolerance
  double atol = 1e-12;     ///< absolute tolerance, every component
  long max_steps = 100000; ///< internal steps allowed in one integrate() call
  /// Hard cap on the independent variable: integrate() never goes past it, so t_end may be
  /// +infinity when an event is expected to end the integration.
  double t_max = std::numeric_limits<double>::infinity();
  CvodeMethod method = CvodeMethod::adams;
  double max_step = 0.0;     ///< largest internal step (0: no limit); bounds missed roots
  double initial_step = 0.0; ///< first step (0: CVODE's estimate)
};

class CvodeSolver {
public:
  /// dy/dt = f(t, y); write f into `dydt` (same size as y).
  using Rhs = std::function<void(double t, std::span<const double> y, std::span<double> dydt)>;
  /// Called at t0, at every output time and at the final time with the solution there.
  using Observer = std::function<void(double t, std::span<const double> y)>;

  using Method = CvodeMethod;
  using Options = CvodeOptions;

  /// A root function: the integration stops where g(t, y) crosses zero in `direction`.
  struct Event {
    enum class Direction { any, increasing, decreasing };
    std::function<double(double t, std::span<const double> y)> g;
    Direction direction = Direction::any;
    /// Decides at a root whether to stop there (empty: always stop). Returning false makes the
    /// event non-terminal at this root: the integration continues through it (e.g. a target's
    /// supporting line crossed outside the target segment).
    std::function<bool(double t, std::span<const double> y)> stop_if;
  };

  struct Outcome {
    enum class Status {
      end_reached,   ///< t = t_end
      t_max_reached, ///< t = Options::t_max < t_end
      event,         ///< an event stopped the integration at t
    };
    Status status = Status::end_reached;
    double t = 0.0;                   ///< where the integration stopped
    std::optional<std::size_t> event; ///< index of the lowest-numbered event that stopped it
    std::vector<std::size_t> fired;   ///< every event that stopped it at t (simultaneous roots)
    long steps = 0;                   ///< internal steps taken in this call
    long rhs_evaluations = 0;         ///< right-hand-side evaluations in this call
  };

  /// A system of `n` >= 1 equations. Throws InternalError if SUNDIALS cannot be set up.
  CvodeSolver(std::size_t n, Rhs rhs, Options options = {});
  ~CvodeSolver();
  CvodeSolver(CvodeSolver&&) noexcept;
  CvodeSolver& operator=(CvodeSolver&&) noexcept;
  CvodeSolver(const CvodeSolver&) = delete;
  CvodeSolver& operator=(const CvodeSolver&) = delete;

  /// Integrates from (t0, y) towards t_end > t0 (capped at Options::t_max) and leaves the
  /// solution where it stopped in `y`. `observer` gets the solution at t0, every
  /// `output_interval` > 0 (exact times t0 + k * interval, interpolated by CVODE) or, with
  /// `output_interval` = 0, after every internal step; and at the stopping point. Roots are
  /// detected as sign changes between internal steps: a root function that changes sign twice
  /// within one step is missed (bound the step with Options::max_step). Throws what a callback
  /// threw, or InternalError naming the CVODE function and its flag.
  Outcome integrate(double t0, std::span<double> y, double t_end,
                    std::span<const Event> events = {}, const Observer& observer = {},
                    double output_interval = 0.0);

  std::size_t size() const;
  const Options& options() const;

  struct Impl; ///< opaque: the SUNDIALS state, defined in cvode_solver.cpp

private:
  std::unique_ptr<Impl> impl_;
};

const char* name_of(CvodeSolver::Outcome::Status s);

} // namespace chute::design
