#include "segrheo/dae/ida_stepper.hpp"

#include <ida/ida.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_band.h>
#include <sunmatrix/sunmatrix_band.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>

#include "segrheo/errors.hpp"
#include "segrheo/format.hpp"

namespace segrheo {

namespace {
// IDAGetReturnFlagName returns a malloc'ed string that the caller must free.
std::string flag_name(long flag) {
  char* name = IDAGetReturnFlagName(flag);
  std::string out = name != nullptr ? name : "IDA flag " + std::to_string(flag);
  std::free(name);
  return out;
}
}  // namespace

struct IdaStepper::Impl {
  Residual residual;
  RootFunction root;
  TridiagonalJacobian jacobian;
  BandJacobian band_jacobian;
  std::vector<double> lower, diagonal, upper;  // the jacobian's output, reused
  std::exception_ptr error;
  SUNContext ctx = nullptr;
  void* ida = nullptr;
  N_Vector y = nullptr;
  N_Vector yp = nullptr;
  N_Vector id = nullptr;
  N_Vector work = nullptr;
  SUNMatrix matrix = nullptr;
  SUNLinearSolver solver = nullptr;
  sunindextype n = 0;
  std::string last_message;  // IDA's own account of its last error (it would print it)
  double rtol = 0.0, atol = 0.0;
  std::vector<bool> fractions;

  ~Impl() {
    if (ida != nullptr) IDAFree(&ida);
    if (solver != nullptr) SUNLinSolFree(solver);
    if (matrix != nullptr) SUNMatDestroy(matrix);
    for (N_Vector v : {y, yp, id, work})
      if (v != nullptr) N_VDestroy(v);
    if (ctx != nullptr) SUNContext_Free(&ctx);
  }

  void check(int flag, const char* call) const {
    if (flag < 0) {
      throw SolverError(std::string("IDA: ") + call + " failed with " + flag_name(flag));
    }
  }
};

namespace {

int residual_trampoline(realtype t, N_Vector y, N_Vector yp, N_Vector r, void* user) {
  auto* impl = static_cast<IdaStepper::Impl*>(user);
  try {
    return impl->residual(t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp), N_VGetArrayPointer(r));
  } catch (...) {
    impl->error = std::current_exception();
    return -1;
  }
}

int root_trampoline(realtype t, N_Vector y, N_Vector yp, realtype* g, void* user) {
  auto* impl = static_cast<IdaStepper::Impl*>(user);
  try {
    g[0] = impl->root(t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp));
    return 0;
  } catch (...) {
    impl->error = std::current_exception();
    return -1;
  }
}

int jacobian_trampoline(realtype t, realtype cj, N_Vector y, N_Vector, N_Vector, SUNMatrix jac,
                        void* user, N_Vector, N_Vector, N_Vector) {
  auto* impl = static_cast<IdaStepper::Impl*>(user);
  try {
    impl->jacobian(t, cj, N_VGetArrayPointer(y), impl->lower, impl->diagonal, impl->upper);
    const sunindextype n = impl->n;
    for (sunindextype j = 0; j < n; ++j) {  // column j: rows j - 1, j, j + 1
      realtype* column = SM_COLUMN_B(jac, j);
      const auto u = static_cast<std::size_t>(j);
      SM_COLUMN_ELEMENT_B(column, j, j) = impl->diagonal[u];
      if (j > 0) SM_COLUMN_ELEMENT_B(column, j - 1, j) = impl->upper[u - 1];
      if (j + 1 < n) SM_COLUMN_ELEMENT_B(column, j + 1, j) = impl->lower[u + 1];
    }
    return 0;
  } catch (...) {
    impl->error = std::current_exception();
    return -1;
  }
}

int band_jacobian_trampoline(realtype t, realtype cj, N_Vector y, N_Vector, N_Vector, SUNMatrix jac,
                             void* user, N_Vector, N_Vector, N_Vector) {
  auto* impl = static_cast<IdaStepper::Impl*>(user);
  try {
    const sunindextype upper = SM_UBAND_B(jac), lower = SM_LBAND_B(jac);
    impl->band_jacobian(t, cj, N_VGetArrayPointer(y), [&](int row, int column, double value) {
      if (column - row > upper || row - column > lower)
        throw SolverError("band Jacobian: entry (" + std::to_string(row) + ", " +
                          std::to_string(column) + ") outside the declared bands");
      SM_ELEMENT_B(jac, row, column) += value;
    });
    return 0;
  } catch (...) {
    impl->error = std::current_exception();
    return -1;
  }
}

int error_weights(N_Vector y, N_Vector ewt, void* user) {
  const auto* impl = static_cast<const IdaStepper::Impl*>(user);
  const double* v = N_VGetArrayPointer(y);
  double* w = N_VGetArrayPointer(ewt);
  for (sunindextype i = 0; i < impl->n; ++i) {
    const double size = impl->fractions[static_cast<std::size_t>(i)]
                            ? std::min(std::abs(v[i]), std::abs(1.0 - v[i]))
                            : std::abs(v[i]);
    w[i] = 1.0 / (impl->rtol * size + impl->atol);
  }
  return 0;
}

void error_handler(int, const char*, const char* function, char* msg, void* user) {
  auto* impl = static_cast<IdaStepper::Impl*>(user);
  impl->last_message = std::string(function) + ": " + msg;
}

std::string advice(int flag) {
  switch (flag) {
    case IDA_TOO_MUCH_WORK:
      return "raise solver.max_steps, or loosen solver.rtol/atol";
    case IDA_TOO_MUCH_ACC:
      return "loosen solver.rtol/atol";
    case IDA_ERR_FAIL:
    case IDA_CONV_FAIL:
    case IDA_REP_RES_ERR:
      return "try the default scheme (sg_logmean), more cells, or a clustered grid; a scheme that "
             "leaves [0, 1] makes the closures undefined";
    case IDA_LINIT_FAIL:
    case IDA_LSETUP_FAIL:
    case IDA_LSOLVE_FAIL:
      return "the Jacobian is singular: check that the flow is sheared everywhere";
    default:
      return "check the case parameters";
  }
}

}  // namespace

IdaStepper::IdaStepper(Residual residual, const std::vector<double>& y0,
                       const std::vector<double>& yp0, const std::vector<double>& ids,
                       const IdaSettings& settings)
    : impl_(std::make_unique<Impl>()), y_(y0), yp_(yp0) {
  Impl& m = *impl_;
  m.residual = std::move(residual);
  m.n = static_cast<sunindextype>(y0.size());
  m.check(SUNContext_Create(nullptr, &m.ctx), "SUNContext_Create");
  m.y = N_VNew_Serial(m.n, m.ctx);
  m.yp = N_VNew_Serial(m.n, m.ctx);
  m.id = N_VNew_Serial(m.n, m.ctx);
  m.work = N_VNew_Serial(m.n, m.ctx);
  if (m.y == nullptr || m.yp == nullptr || m.id == nullptr || m.work == nullptr)
    throw SolverError("IDA: cannot allocate vectors");
  std::copy(y0.begin(), y0.end(), N_VGetArrayPointer(m.y));
  std::copy(yp0.begin(), yp0.end(), N_VGetArrayPointer(m.yp));
  std::copy(ids.begin(), ids.end(), N_VGetArrayPointer(m.id));
  m.ida = IDACreate(m.ctx);
  if (m.ida == nullptr) throw SolverError("IDA: IDACreate failed");
  m.check(IDAInit(m.ida, residual_trampoline, 0.0, m.y, m.yp), "IDAInit");
  m.check(IDASetUserData(m.ida, &m), "IDASetUserData");
  m.check(IDASetErrHandlerFn(m.ida, error_handler, &m), "IDASetErrHandlerFn");
  m.rtol = settings.rtol;
  m.atol = settings.atol;
  m.fractions = settings.fraction_components;
  if (m.fractions.empty()) {
    m.check(IDASStolerances(m.ida, settings.rtol, settings.atol), "IDASStolerances");
  } else {
    if (static_cast<sunindextype>(m.fractions.size()) != m.n)
      throw SolverError("IDA: fraction_components has the wrong size");
    m.check(IDAWFtolerances(m.ida, error_weights), "IDAWFtolerances");
  }
  m.check(IDASetId(m.ida, m.id), "IDASetId");
  m.check(IDASetMaxNumSteps(m.ida, settings.max_steps), "IDASetMaxNumSteps");
  m.check(IDASetStopTime(m.ida, settings.t_stop), "IDASetStopTime");
  m.matrix = SUNBandMatrix(m.n, settings.upper_bandwidth, settings.lower_bandwidth, m.ctx);
  m.solver = SUNLinSol_Band(m.y, m.matrix, m.ctx);
  if (m.matrix == nullptr || m.solver == nullptr) throw SolverError("IDA: cannot allocate band");
  m.check(IDASetLinearSolver(m.ida, m.solver, m.matrix), "IDASetLinearSolver");
}

IdaStepper::~IdaStepper() = default;

void IdaStepper::set_root(RootFunction g) {
  impl_->root = std::move(g);
  impl_->check(IDARootInit(impl_->ida, 1, root_trampoline), "IDARootInit");
  int direction = -1;
  impl_->check(IDASetRootDirection(impl_->ida, &direction), "IDASetRootDirection");
}

void IdaStepper::set_tridiagonal_jacobian(TridiagonalJacobian jacobian) {
  if (SM_UBAND_B(impl_->matrix) < 1 || SM_LBAND_B(impl_->matrix) < 1)
    throw SolverError("IDA: a tridiagonal Jacobian needs both bandwidths >= 1");
  impl_->jacobian = std::move(jacobian);
  impl_->check(IDASetJacFn(impl_->ida, jacobian_trampoline), "IDASetJacFn");
}

void IdaStepper::set_band_jacobian(BandJacobian jacobian) {
  impl_->band_jacobian = std::move(jacobian);
  impl_->check(IDASetJacFn(impl_->ida, band_jacobian_trampoline), "IDASetJacFn");
}

void IdaStepper::consistent_initial_conditions(double t_first_output) {
  Impl& m = *impl_;
  const int flag = IDACalcIC(m.ida, IDA_YA_YDP_INIT, t_first_output);
  if (m.error) std::rethrow_exception(m.error);
  if (flag < 0)
    throw SolverError(std::string("IDACalcIC failed with ") + flag_name(flag) + " (" +
                      m.last_message +
                      "): the initial state has no consistent algebraic unknowns; " + advice(flag));
  m.check(IDAGetConsistentIC(m.ida, m.y, m.yp), "IDAGetConsistentIC");
  std::copy_n(N_VGetArrayPointer(m.y), m.n, y_.begin());
  std::copy_n(N_VGetArrayPointer(m.yp), m.n, yp_.begin());
}

IdaStepper::Outcome IdaStepper::step() {
  Impl& m = *impl_;
  realtype t_reached = t_;
  const int flag = IDASolve(m.ida, t_ + 1.0, &t_reached, m.y, m.yp, IDA_ONE_STEP);
  if (m.error) {
    std::exception_ptr e = m.error;
    m.error = nullptr;
    try {
      std::rethrow_exception(e);
    } catch (const std::exception& ex) {
      throw SolverError("at t = " + fmt_g(t_reached) + ": " + ex.what());
    }
  }
  if (flag < 0) {
    throw SolverError("IDASolve failed at t = " + fmt_g(t_reached) + " with " + flag_name(flag) +
                      " (" + m.last_message + "); " + advice(flag));
  }
  t_ = t_reached;
  std::copy_n(N_VGetArrayPointer(m.y), m.n, y_.begin());
  std::copy_n(N_VGetArrayPointer(m.yp), m.n, yp_.begin());
  if (flag == IDA_ROOT_RETURN) return Outcome::root;
  if (flag == IDA_TSTOP_RETURN) return Outcome::stop;
  return Outcome::step;
}

std::vector<double> IdaStepper::interpolate(double t) const {
  impl_->check(IDAGetDky(impl_->ida, t, 0, impl_->work), "IDAGetDky");
  const double* w = N_VGetArrayPointer(impl_->work);
  return {w, w + impl_->n};
}

IdaStatistics IdaStepper::statistics() const {
  IdaStatistics s;
  void* ida = impl_->ida;
  IDAGetNumSteps(ida, &s.steps);
  IDAGetNumResEvals(ida, &s.residual_evaluations);
  IDAGetNumJacEvals(ida, &s.jacobian_evaluations);
  IDAGetNumNonlinSolvIters(ida, &s.nonlinear_iterations);
  IDAGetNumNonlinSolvConvFails(ida, &s.nonlinear_failures);
  IDAGetNumErrTestFails(ida, &s.error_test_failures);
  IDAGetLastOrder(ida, &s.last_order);
  IDAGetLastStep(ida, &s.last_step);
  return s;
}

}  // namespace segrheo
