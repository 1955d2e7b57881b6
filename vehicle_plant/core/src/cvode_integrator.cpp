#include "ifom/plant/cvode_integrator.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <stdexcept>
#include <string>

namespace ifom::plant {

namespace {

constexpr int kRootCount = 2;
constexpr int kStandstillRoot = 0;
constexpr int kBreakpointRoot = 1;
constexpr int kFixedPointAccelerationVectors = 0; // plain fixed-point iteration
constexpr int kUnrecoverableError = -1;
constexpr double kInactiveRoot = -1.0; // a root function that never crosses 0

void check(int code, const char *function) {
  if (code < 0) {
    throw std::runtime_error(std::string("CVODE: ") + function + " failed with code " +
                             std::to_string(code));
  }
}

template <typename T> T *check_created(T *object, const char *function) {
  if (object == nullptr) {
    throw std::runtime_error(std::string("CVODE: ") + function + " returned null");
  }
  return object;
}

StateVector to_state(N_Vector v) {
  StateVector y;
  const sunrealtype *data = N_VGetArrayPointer(v);
  std::copy(data, data + kStateSize, y.begin());
  return y;
}

// The accumulating states (position, energies) are integrated as increments from the
// interval's start, so that the relative tolerance applies to what the interval adds,
// not to the chainage or the energy drawn since the start of the run.
bool is_accumulated(std::size_t index) {
  return index != kSpeed;
}

StateVector increments_origin(const StateVector &y) {
  StateVector origin{};
  for (std::size_t i = 0; i < kStateSize; ++i) {
    origin[i] = is_accumulated(i) ? y[i] : 0.0;
  }
  return origin;
}

StateVector add(const StateVector &a, const StateVector &b) {
  StateVector sum;
  for (std::size_t i = 0; i < kStateSize; ++i) {
    sum[i] = a[i] + b[i];
  }
  return sum;
}

void from_state(const StateVector &y, N_Vector v) {
  std::copy(y.begin(), y.end(), N_VGetArrayPointer(v));
}

} // namespace

// What the C callbacks see: the model, the inputs, the state at the interval's start
// (origin of the increments) and the breakpoint of the interval.
struct CallbackData {
  const LongitudinalModel *model{nullptr};
  ModelInputs inputs;
  StateVector origin{};
  double next_breakpoint_m{std::numeric_limits<double>::infinity()}; // [m]
};

struct CvodeIntegrator::Impl {
  SUNContext context{nullptr};
  N_Vector y{nullptr};
  N_Vector absolute_tolerance{nullptr};
  SUNNonlinearSolver solver{nullptr};
  void *cvode{nullptr};
  CallbackData data;

  ~Impl() {
    CVodeFree(&cvode);
    SUNNonlinSolFree(solver);
    N_VDestroy(absolute_tolerance);
    N_VDestroy(y);
    SUNContext_Free(&context);
  }

  // dy/dt = f(y, inputs, track under the centre), mode moving.
  static int rhs(sunrealtype, N_Vector y, N_Vector ydot, void *user_data) {
    const auto *data = static_cast<const CallbackData *>(user_data);
    try {
      const StateVector state = add(data->origin, to_state(y));
      from_state(data->model->derivative(state, data->inputs,
                                         data->model->track_under_vehicle(state),
                                         MotionMode::moving),
                 ydot);
      return 0;
    } catch (const std::exception &) {
      return kUnrecoverableError;
    }
  }

  static int roots(sunrealtype, N_Vector y, sunrealtype *g, void *user_data) {
    const auto *data = static_cast<const CallbackData *>(user_data);
    const StateVector state = add(data->origin, to_state(y));
    g[kStandstillRoot] = state[kSpeed];
    g[kBreakpointRoot] = std::isfinite(data->next_breakpoint_m)
                             ? data->model->centre_m(state) - data->next_breakpoint_m
                             : kInactiveRoot;
    return 0;
  }
};

CvodeIntegrator::CvodeIntegrator(IntegratorTolerances tolerances)
    : impl_(std::make_unique<Impl>()), tolerances_(tolerances) {
  Impl &m = *impl_;
  check(SUNContext_Create(nullptr, &m.context), "SUNContext_Create");
  m.y = check_created(N_VNew_Serial(kStateSize, m.context), "N_VNew_Serial");
  m.absolute_tolerance = check_created(N_VNew_Serial(kStateSize, m.context), "N_VNew_Serial");
  from_state(StateVector{}, m.y);
  from_state(tolerances_.absolute, m.absolute_tolerance);

  m.cvode = check_created(CVodeCreate(CV_ADAMS, m.context), "CVodeCreate");
  check(CVodeInit(m.cvode, &Impl::rhs, 0.0, m.y), "CVodeInit");
  check(CVodeSetUserData(m.cvode, &m.data), "CVodeSetUserData");
  check(CVodeSVtolerances(m.cvode, tolerances_.relative, m.absolute_tolerance),
        "CVodeSVtolerances");
  m.solver = check_created(SUNNonlinSol_FixedPoint(m.y, kFixedPointAccelerationVectors, m.context),
                           "SUNNonlinSol_FixedPoint");
  check(CVodeSetNonlinearSolver(m.cvode, m.solver), "CVodeSetNonlinearSolver");
  check(CVodeRootInit(m.cvode, kRootCount, &Impl::roots), "CVodeRootInit");
  int directions[kRootCount];
  directions[kStandstillRoot] = -1; // speed falling
  directions[kBreakpointRoot] = +1; // centre passing the breakpoint forwards
  check(CVodeSetRootDirection(m.cvode, directions), "CVodeSetRootDirection");
  // Starting from rest, g0 = v is 0 at the initial time: expected, not a warning.
  check(CVodeSetNoInactiveRootWarn(m.cvode), "CVodeSetNoInactiveRootWarn");
}

CvodeIntegrator::~CvodeIntegrator() = default;

CvodeIntegrator::Result CvodeIntegrator::advance(const LongitudinalModel &model,
                                                 const ModelInputs &inputs, double time_s,
                                                 StateVector &y, double end_time_s) {
  Impl &m = *impl_;
  m.data.model = &model;
  m.data.inputs = inputs;
  m.data.next_breakpoint_m = model.next_track_breakpoint_m(model.centre_m(y));
  m.data.origin = increments_origin(y);

  StateVector start{};
  start[kSpeed] = y[kSpeed];
  from_state(start, m.y);
  check(CVodeReInit(m.cvode, time_s, m.y), "CVodeReInit");
  check(CVodeSetStopTime(m.cvode, end_time_s), "CVodeSetStopTime");

  sunrealtype reached_s = time_s;
  const int flag = CVode(m.cvode, end_time_s, m.y, &reached_s, CV_NORMAL);

  long count = 0;
  ++statistics_.intervals;
  check(CVodeGetNumSteps(m.cvode, &count), "CVodeGetNumSteps");
  statistics_.steps += count;
  check(CVodeGetNumRhsEvals(m.cvode, &count), "CVodeGetNumRhsEvals");
  statistics_.rhs_evaluations += count;
  check(CVodeGetNumGEvals(m.cvode, &count), "CVodeGetNumGEvals");
  statistics_.root_evaluations += count;
  check(CVodeGetNumErrTestFails(m.cvode, &count), "CVodeGetNumErrTestFails");
  statistics_.error_test_failures += count;
  check(CVodeGetNumNonlinSolvConvFails(m.cvode, &count), "CVodeGetNumNonlinSolvConvFails");
  statistics_.nonlinear_failures += count;
  check(flag, "CVode");

  y = add(m.data.origin, to_state(m.y));
  Result result;
  result.time_s = reached_s;
  if (flag == CV_ROOT_RETURN) {
    int found[kRootCount] = {0, 0};
    check(CVodeGetRootInfo(m.cvode, found), "CVodeGetRootInfo");
    result.reason =
        found[kStandstillRoot] != 0 ? StopReason::standstill : StopReason::track_breakpoint;
  } else {
    result.time_s = end_time_s;
  }
  return result;
}

} // namespace ifom::plant
