#include "ifom/plant/multibody_integrator.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <exception>
#include <stdexcept>
#include <string>

namespace ifom::plant {

namespace {

constexpr int kUnrecoverableError = -1;

void check(int code, const char *function) {
  if (code < 0) {
    throw std::runtime_error(std::string("CVODE (multibody): ") + function + " failed with code " +
                             std::to_string(code));
  }
}

template <typename T> T *check_created(T *object, const char *function) {
  if (object == nullptr) {
    throw std::runtime_error(std::string("CVODE (multibody): ") + function + " returned null");
  }
  return object;
}

void from_state(const MultibodyState &y, N_Vector v) {
  std::copy(y.begin(), y.end(), N_VGetArrayPointer(v));
}

MultibodyState to_state(N_Vector v) {
  MultibodyState y;
  const sunrealtype *data = N_VGetArrayPointer(v);
  std::copy(data, data + kMultibodyStateSize, y.begin());
  return y;
}

struct CallbackData {
  const MultibodyModel *model{nullptr};
  const MultibodyExcitation *excitation{nullptr};
};

} // namespace

struct MultibodyIntegrator::Impl {
  SUNContext context{nullptr};
  N_Vector y{nullptr};
  N_Vector absolute_tolerance{nullptr};
  SUNMatrix matrix{nullptr};
  SUNLinearSolver solver{nullptr};
  void *cvode{nullptr};
  CallbackData data;
  bool started{false};
  double time_s{0.0};
  MultibodyState last{};

  ~Impl() {
    CVodeFree(&cvode);
    SUNLinSolFree(solver);
    SUNMatDestroy(matrix);
    N_VDestroy(absolute_tolerance);
    N_VDestroy(y);
    SUNContext_Free(&context);
  }

  static int rhs(sunrealtype t, N_Vector y, N_Vector ydot, void *user_data) {
    const auto *data = static_cast<const CallbackData *>(user_data);
    try {
      from_state(data->model->derivative(to_state(y), data->excitation->at(t)), ydot);
      return 0;
    } catch (const std::exception &) {
      return kUnrecoverableError;
    }
  }
};

MultibodyIntegrator::MultibodyIntegrator(MultibodyTolerances tolerances)
    : impl_(std::make_unique<Impl>()), tolerances_(tolerances) {
  Impl &m = *impl_;
  constexpr auto n = static_cast<sunindextype>(kMultibodyStateSize);
  check(SUNContext_Create(nullptr, &m.context), "SUNContext_Create");
  m.y = check_created(N_VNew_Serial(n, m.context), "N_VNew_Serial");
  m.absolute_tolerance = check_created(N_VNew_Serial(n, m.context), "N_VNew_Serial");
  from_state(MultibodyState{}, m.y);
  MultibodyState atol{};
  for (std::size_t i = 0; i < kDofCount; ++i) {
    atol[i] = tolerances_.displacement;
    atol[kDofCount + i] = tolerances_.velocity;
  }
  from_state(atol, m.absolute_tolerance);
  m.cvode = check_created(CVodeCreate(CV_BDF, m.context), "CVodeCreate");
  check(CVodeInit(m.cvode, &Impl::rhs, 0.0, m.y), "CVodeInit");
  check(CVodeSetUserData(m.cvode, &m.data), "CVodeSetUserData");
  check(CVodeSVtolerances(m.cvode, tolerances_.relative, m.absolute_tolerance),
        "CVodeSVtolerances");
  m.matrix = check_created(SUNDenseMatrix(n, n, m.context), "SUNDenseMatrix");
  m.solver = check_created(SUNLinSol_Dense(m.y, m.matrix, m.context), "SUNLinSol_Dense");
  check(CVodeSetLinearSolver(m.cvode, m.solver, m.matrix), "CVodeSetLinearSolver");
}

MultibodyIntegrator::~MultibodyIntegrator() = default;

void MultibodyIntegrator::advance(const MultibodyModel &model,
                                  const MultibodyExcitation &excitation, double time_s,
                                  MultibodyState &y, double end_time_s) {
  Impl &m = *impl_;
  m.data.model = &model;
  m.data.excitation = &excitation;
  if (!m.started || time_s != m.time_s || y != m.last) {
    from_state(y, m.y);
    check(CVodeReInit(m.cvode, time_s, m.y), "CVodeReInit");
    ++statistics_.reinitialisations;
    m.started = true;
  }
  check(CVodeSetStopTime(m.cvode, end_time_s), "CVodeSetStopTime");
  long before_steps = 0;
  long before_rhs = 0;
  long before_jac = 0;
  long before_rhs_ls = 0;
  long before_etf = 0;
  long before_ncf = 0;
  check(CVodeGetNumSteps(m.cvode, &before_steps), "CVodeGetNumSteps");
  check(CVodeGetNumRhsEvals(m.cvode, &before_rhs), "CVodeGetNumRhsEvals");
  check(CVodeGetNumJacEvals(m.cvode, &before_jac), "CVodeGetNumJacEvals");
  check(CVodeGetNumLinRhsEvals(m.cvode, &before_rhs_ls), "CVodeGetNumLinRhsEvals");
  check(CVodeGetNumErrTestFails(m.cvode, &before_etf), "CVodeGetNumErrTestFails");
  check(CVodeGetNumNonlinSolvConvFails(m.cvode, &before_ncf), "CVodeGetNumNonlinSolvConvFails");

  sunrealtype reached_s = time_s;
  const int flag = CVode(m.cvode, end_time_s, m.y, &reached_s, CV_NORMAL);

  long count = 0;
  check(CVodeGetNumSteps(m.cvode, &count), "CVodeGetNumSteps");
  statistics_.steps += count - before_steps;
  check(CVodeGetNumRhsEvals(m.cvode, &count), "CVodeGetNumRhsEvals");
  statistics_.rhs_evaluations += count - before_rhs;
  check(CVodeGetNumLinRhsEvals(m.cvode, &count), "CVodeGetNumLinRhsEvals");
  statistics_.rhs_evaluations += count - before_rhs_ls;
  check(CVodeGetNumJacEvals(m.cvode, &count), "CVodeGetNumJacEvals");
  statistics_.jacobian_evaluations += count - before_jac;
  check(CVodeGetNumErrTestFails(m.cvode, &count), "CVodeGetNumErrTestFails");
  statistics_.error_test_failures += count - before_etf;
  check(CVodeGetNumNonlinSolvConvFails(m.cvode, &count), "CVodeGetNumNonlinSolvConvFails");
  statistics_.nonlinear_failures += count - before_ncf;
  check(flag, "CVode");

  y = to_state(m.y);
  m.time_s = end_time_s;
  m.last = y;
}

} // namespace ifom::plant
