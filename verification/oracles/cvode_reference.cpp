// oracles/cvode_reference.cpp -- CVODE (SUNDIALS 6.4) behind RAII; Burger's drivers (theory.md §9.1).
#include "oracles/cvode_reference.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace adem::oracle {

struct CvodeReference::Impl {
    Rhs rhs;
    Jacobian jacobian;
    Settings settings;
    std::vector<double> breakpoints;   // sorted, unique, all > t0
    double t = 0.0;                    // time of the state held in y
    double segment_start = 0.0;        // last restart time
    long steps_before_restart = 0;
    long restarts = 0;

    SUNContext context = nullptr;
    N_Vector y = nullptr;
    N_Vector atol = nullptr;
    SUNMatrix matrix = nullptr;
    SUNLinearSolver solver = nullptr;
    void* cvode = nullptr;

    Eigen::VectorXd y_buffer, y_dot_buffer;
    Eigen::MatrixXd jacobian_buffer;
    std::exception_ptr pending;        // thrown by a callback, rethrown after CVODE returns
    std::string last_message;          // CVODE's last error or warning text

    ~Impl()
    {
        if (cvode) CVodeFree(&cvode);
        if (solver) SUNLinSolFree(solver);
        if (matrix) SUNMatDestroy(matrix);
        if (atol) N_VDestroy(atol);
        if (y) N_VDestroy(y);
        if (context) SUNContext_Free(&context);
    }

    long size() const { return static_cast<long>(y_buffer.size()); }

    // Throws when a CVODE call returned a negative flag.
    void check_cvode(int flag, const char* call)
    {
        if (pending) std::rethrow_exception(std::exchange(pending, nullptr));
        if (flag >= 0) return;
        char* name = CVodeGetReturnFlagName(flag);
        std::string what = std::string(call) + " failed with flag " + (name ? name : "?") + " ("
                           + std::to_string(flag) + ")";
        std::free(name);
        if (!last_message.empty()) what += ": " + last_message;
        throw std::runtime_error(what);
    }

    // Throws when any other SUNDIALS call returned a non-zero flag.
    static void check_flag(int flag, const char* call)
    {
        if (flag != 0) throw std::runtime_error(std::string(call) + " failed with flag " + std::to_string(flag));
    }

    template <class P>
    static P check_pointer(P p, const char* call)
    {
        if (!p) throw std::runtime_error(std::string(call) + " returned NULL");
        return p;
    }

    double next_breakpoint() const
    {
        const auto it = std::upper_bound(breakpoints.begin(), breakpoints.end(), t);
        return it == breakpoints.end() ? std::numeric_limits<double>::infinity() : *it;
    }

    // The time the right-hand side sees: inside the open current segment.
    double clamped(double time) const
    {
        const double lo = std::nextafter(segment_start, std::numeric_limits<double>::infinity());
        const double end = next_breakpoint();
        const double hi = std::isinf(end) ? end : std::nextafter(end, -std::numeric_limits<double>::infinity());
        return std::clamp(time, lo, hi);
    }

    static int rhs_callback(sunrealtype time, N_Vector y, N_Vector y_dot, void* user)
    {
        auto* self = static_cast<Impl*>(user);
        try {
            const long n = self->size();
            std::copy_n(N_VGetArrayPointer(y), n, self->y_buffer.data());
            self->rhs(self->clamped(time), self->y_buffer, self->y_dot_buffer);
            if (self->y_dot_buffer.size() != n) throw std::runtime_error("CvodeReference: rhs resized y_dot");
            std::copy_n(self->y_dot_buffer.data(), n, N_VGetArrayPointer(y_dot));
            return 0;
        } catch (...) {
            self->pending = std::current_exception();
            return -1;   // unrecoverable: CVODE stops with CV_RHSFUNC_FAIL
        }
    }

    static int jacobian_callback(sunrealtype time, N_Vector y, N_Vector /*fy*/, SUNMatrix jac, void* user,
                                 N_Vector, N_Vector, N_Vector)
    {
        auto* self = static_cast<Impl*>(user);
        try {
            const long n = self->size();
            std::copy_n(N_VGetArrayPointer(y), n, self->y_buffer.data());
            self->jacobian_buffer.setZero(n, n);
            self->jacobian(self->clamped(time), self->y_buffer, self->jacobian_buffer);
            for (long i = 0; i < n; ++i)
                for (long j = 0; j < n; ++j) SM_ELEMENT_D(jac, i, j) = self->jacobian_buffer(i, j);
            return 0;
        } catch (...) {
            self->pending = std::current_exception();
            return -1;
        }
    }

    static void error_callback(int, const char* module, const char* function, char* msg, void* user)
    {
        static_cast<Impl*>(user)->last_message = std::string(module) + "::" + function + ": " + msg;
    }

    // Integrates from t to target (<= next breakpoint), stopping exactly there.
    void integrate_to(double target)
    {
        if (target == t) return;
        check_cvode(CVodeSetStopTime(cvode, target), "CVodeSetStopTime");
        sunrealtype reached = t;
        const int flag = CVode(cvode, target, y, &reached, CV_NORMAL);
        check_cvode(flag, "CVode");
        if (reached != target)
            throw std::runtime_error("CVode returned at t = " + std::to_string(reached) + " instead of the stop time "
                                     + std::to_string(target));
        t = target;
    }

    void restart()
    {
        long n_steps = 0;
        check_cvode(CVodeGetNumSteps(cvode, &n_steps), "CVodeGetNumSteps");
        steps_before_restart += n_steps;
        check_cvode(CVodeReInit(cvode, t, y), "CVodeReInit");
        segment_start = t;
        ++restarts;
    }
};

CvodeReference::CvodeReference(Rhs rhs, Jacobian jacobian, double t0, const Eigen::VectorXd& y0, Settings settings)
    : impl_(std::make_unique<Impl>())
{
    Impl& m = *impl_;
    const long n = y0.size();
    if (n == 0) throw std::invalid_argument("CvodeReference: empty initial state");
    if (settings.atol.size() != n)
        throw std::invalid_argument("CvodeReference: atol has " + std::to_string(settings.atol.size())
                                    + " components, the state " + std::to_string(n));
    if (!(settings.rtol > 0.0) || !(settings.atol.minCoeff() > 0.0))
        throw std::invalid_argument("CvodeReference: rtol and every atol must be > 0");
    m.rhs = std::move(rhs);
    m.jacobian = std::move(jacobian);
    m.settings = std::move(settings);
    m.t = t0;
    m.segment_start = t0;
    for (double b : m.settings.breakpoints)
        if (b > t0) m.breakpoints.push_back(b);
    std::sort(m.breakpoints.begin(), m.breakpoints.end());
    m.breakpoints.erase(std::unique(m.breakpoints.begin(), m.breakpoints.end()), m.breakpoints.end());
    m.y_buffer.resize(n);
    m.y_dot_buffer.resize(n);

    Impl::check_flag(SUNContext_Create(nullptr, &m.context), "SUNContext_Create");
    m.y = Impl::check_pointer(N_VNew_Serial(n, m.context), "N_VNew_Serial");
    m.atol = Impl::check_pointer(N_VNew_Serial(n, m.context), "N_VNew_Serial");
    std::copy_n(y0.data(), n, N_VGetArrayPointer(m.y));
    std::copy_n(m.settings.atol.data(), n, N_VGetArrayPointer(m.atol));
    m.matrix = Impl::check_pointer(SUNDenseMatrix(n, n, m.context), "SUNDenseMatrix");
    m.solver = Impl::check_pointer(SUNLinSol_Dense(m.y, m.matrix, m.context), "SUNLinSol_Dense");
    m.cvode = Impl::check_pointer(CVodeCreate(CV_BDF, m.context), "CVodeCreate");
    m.check_cvode(CVodeSetErrHandlerFn(m.cvode, &Impl::error_callback, &m), "CVodeSetErrHandlerFn");
    m.check_cvode(CVodeInit(m.cvode, &Impl::rhs_callback, t0, m.y), "CVodeInit");
    m.check_cvode(CVodeSetUserData(m.cvode, &m), "CVodeSetUserData");
    m.check_cvode(CVodeSVtolerances(m.cvode, m.settings.rtol, m.atol), "CVodeSVtolerances");
    m.check_cvode(CVodeSetLinearSolver(m.cvode, m.solver, m.matrix), "CVodeSetLinearSolver");
    m.check_cvode(CVodeSetJacFn(m.cvode, &Impl::jacobian_callback), "CVodeSetJacFn");
    m.check_cvode(CVodeSetMaxNumSteps(m.cvode, m.settings.max_steps), "CVodeSetMaxNumSteps");
}

CvodeReference::~CvodeReference() = default;

Eigen::VectorXd CvodeReference::advance_to(double time)
{
    Impl& m = *impl_;
    if (!(time >= m.t) || std::isinf(time))
        throw std::invalid_argument("CvodeReference::advance_to: t = " + std::to_string(time)
                                    + " is before the current time " + std::to_string(m.t) + " or not finite");
    while (m.t < time) {
        const double end = m.next_breakpoint();
        if (end <= time) {
            m.integrate_to(end);   // stop at the jump, restart from there on its other side
            m.restart();
        } else {
            m.integrate_to(time);
        }
    }
    Eigen::VectorXd out(m.size());
    std::copy_n(N_VGetArrayPointer(m.y), m.size(), out.data());
    return out;
}

std::vector<Eigen::VectorXd> CvodeReference::solve_at(const std::vector<double>& times)
{
    std::vector<Eigen::VectorXd> out;
    out.reserve(times.size());
    for (double time : times) out.push_back(advance_to(time));
    return out;
}

double CvodeReference::time() const { return impl_->t; }

long CvodeReference::steps() const
{
    long n_steps = 0;
    impl_->check_cvode(CVodeGetNumSteps(impl_->cvode, &n_steps), "CVodeGetNumSteps");
    return impl_->steps_before_restart + n_steps;
}

long CvodeReference::restarts() const { return impl_->restarts; }

// --- Burger's drivers -------------------------------------------------------------------

namespace {

void require_integrable(const BurgersConstants& c, const char* who)
{
    validate(c);
    if (std::isinf(c.k_maxwell) || std::isinf(c.k_kelvin) || !(c.c_kelvin > 0.0))
        throw std::invalid_argument(std::string(who)
                                    + ": needs finite k_maxwell, k_kelvin and c_kelvin > 0 (c_maxwell, c_kelvin may be inf)");
}

Eigen::VectorXd pair(double a, double b)
{
    Eigen::VectorXd v(2);
    v << a, b;
    return v;
}

}  // namespace

Eigen::Vector2d displacement_driven_rate(const BurgersConstants& c, double u_dot, const Eigen::Vector2d& y)
{
    const double kelvin_rate = (y[0] - c.k_kelvin * y[1]) / c.c_kelvin;                 // theory.md §5.1
    return {c.k_maxwell * (u_dot - y[0] / c.c_maxwell - kelvin_rate), kelvin_rate};
}

Eigen::Matrix2d displacement_driven_jacobian(const BurgersConstants& c)
{
    Eigen::Matrix2d j;                                                                  // theory.md §9.1
    j << -c.k_maxwell * (1.0 / c.c_maxwell + 1.0 / c.c_kelvin), c.k_maxwell * c.k_kelvin / c.c_kelvin,
        1.0 / c.c_kelvin, -c.k_kelvin / c.c_kelvin;
    return j;
}

Eigen::Vector2d force_driven_rate(const BurgersConstants& c, double force, const Eigen::Vector2d& y)
{
    return {(force - c.k_kelvin * y[0]) / c.c_kelvin, force / c.c_maxwell};            // theory.md §9.1, creep form
}

Eigen::Matrix2d force_driven_jacobian(const BurgersConstants& c)
{
    Eigen::Matrix2d j;
    j << -c.k_kelvin / c.c_kelvin, 0.0, 0.0, 0.0;
    return j;
}

std::vector<ChannelState> integrate_displacement_driven(const BurgersConstants& c,
                                                        const std::function<double(double)>& u_dot,
                                                        ChannelState initial, double t0,
                                                        const std::vector<double>& times,
                                                        const std::vector<double>& breakpoints,
                                                        const CvodeTolerances& tol)
{
    require_integrable(c, "integrate_displacement_driven");
    const Eigen::Matrix2d jac = displacement_driven_jacobian(c);
    auto rhs = [&](double t, const Eigen::VectorXd& y, Eigen::VectorXd& y_dot) {
        y_dot = displacement_driven_rate(c, u_dot(t), Eigen::Vector2d(y[0], y[1]));
    };
    auto jacobian = [&](double, const Eigen::VectorXd&, Eigen::MatrixXd& j) { j = jac; };
    CvodeReference solver(rhs, jacobian, t0, pair(initial.force, initial.u_kelvin),
                          {.rtol = tol.rtol, .atol = pair(tol.atol_0, tol.atol_1), .breakpoints = breakpoints});
    std::vector<ChannelState> out;
    out.reserve(times.size());
    for (double t : times) {
        const Eigen::VectorXd y = solver.advance_to(t);
        out.push_back({.force = y[0], .u_kelvin = y[1]});
    }
    return out;
}

std::vector<double> integrate_force_driven(const BurgersConstants& c, const std::function<double(double)>& force,
                                           double t0, const std::vector<double>& times,
                                           const std::vector<double>& breakpoints, const CvodeTolerances& tol)
{
    require_integrable(c, "integrate_force_driven");
    const Eigen::Matrix2d jac = force_driven_jacobian(c);
    auto rhs = [&](double t, const Eigen::VectorXd& y, Eigen::VectorXd& y_dot) {
        y_dot = force_driven_rate(c, force(t), Eigen::Vector2d(y[0], y[1]));
    };
    auto jacobian = [&](double, const Eigen::VectorXd&, Eigen::MatrixXd& j) { j = jac; };
    CvodeReference solver(rhs, jacobian, t0, pair(0.0, 0.0),
                          {.rtol = tol.rtol, .atol = pair(tol.atol_0, tol.atol_1), .breakpoints = breakpoints});
    std::vector<double> out;
    out.reserve(times.size());
    for (double t : times) {
        const Eigen::VectorXd y = solver.advance_to(t);
        out.push_back(force(t) / c.k_maxwell + y[0] + y[1]);
    }
    return out;
}

std::vector<double> integrate_strain_driven(const BurgersMaterial& m, const std::function<double(double)>& eps_dot,
                                            double t0, const std::vector<double>& times,
                                            const std::vector<double>& breakpoints, const CvodeTolerances& tol)
{
    const std::vector<ChannelState> states =
        integrate_displacement_driven(as_constants(m), eps_dot, {}, t0, times, breakpoints, tol);
    std::vector<double> sigma;
    sigma.reserve(states.size());
    for (const ChannelState& s : states) sigma.push_back(s.force);
    return sigma;
}

std::vector<double> integrate_stress_driven(const BurgersMaterial& m, const std::function<double(double)>& sigma,
                                            double t0, const std::vector<double>& times,
                                            const std::vector<double>& breakpoints, const CvodeTolerances& tol)
{
    return integrate_force_driven(as_constants(m), sigma, t0, times, breakpoints, tol);
}

}  // namespace adem::oracle
