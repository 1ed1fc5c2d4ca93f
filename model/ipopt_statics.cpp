#include "model/ipopt_statics.h"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

namespace ankle {
namespace {

using Ipopt::Index;
using Ipopt::Number;

class EnergyNlp : public Ipopt::TNLP {
public:
    EnergyNlp(const GeneralizedLoads& loads, const Pose& start, double moment_Nm)
        : loads_(loads), start_(start), moment_Nm_(moment_Nm), n_(loads.dofs()) {}

    bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& style) override {
        n = n_;
        m = 0;
        nnz_jac_g = 0;
        nnz_h_lag = n_ * (n_ + 1) / 2;  // dense lower triangle
        style = C_STYLE;
        return true;
    }
    bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index, Number*, Number*) override {
        for (Index i = 0; i < n; ++i) {
            x_l[i] = -2e19;  // Ipopt's "no bound"
            x_u[i] = 2e19;
        }
        return true;
    }
    bool get_starting_point(Index n, bool, Number* x, bool, Number*, Number*, Index, bool, Number*) override {
        for (Index i = 0; i < n; ++i) x[i] = 0;
        return true;
    }
    bool eval_f(Index, const Number* x, bool new_x, Number& f) override {
        update(x, new_x);
        f = at_.energy_Nmm;
        return std::isfinite(f);
    }
    bool eval_grad_f(Index n, const Number* x, bool new_x, Number* g) override {
        update(x, new_x);
        for (Index i = 0; i < n; ++i) g[i] = -at_.Q[i];
        return at_.Q.allFinite();
    }
    bool eval_g(Index, const Number*, bool, Index, Number*) override { return true; }
    bool eval_jac_g(Index, const Number*, bool, Index, Index, Index*, Index*, Number*) override { return true; }
    bool eval_h(Index n, const Number* x, bool new_x, Number obj_factor, Index, const Number*, bool, Index,
                Index* iRow, Index* jCol, Number* values) override {
        Index k = 0;
        if (values == nullptr) {
            for (Index i = 0; i < n; ++i)
                for (Index j = 0; j <= i; ++j, ++k) {
                    iRow[k] = i;
                    jCol[k] = j;
                }
            return true;
        }
        update(x, new_x);
        for (Index i = 0; i < n; ++i)
            for (Index j = 0; j <= i; ++j, ++k) values[k] = obj_factor * 0.5 * (at_.K(i, j) + at_.K(j, i));
        return at_.K.allFinite();
    }
    void finalize_solution(Ipopt::SolverReturn status, Index, const Number* x, const Number*, const Number*, Index,
                           const Number*, const Number*, Number, const Ipopt::IpoptData*,
                           Ipopt::IpoptCalculatedQuantities*) override {
        final_status = status;
        GenVector dx = Eigen::Map<const Eigen::VectorXd>(x, n_);
        final_pose = loads_.displaced(start_, dx);
    }

    Ipopt::SolverReturn final_status = Ipopt::INTERNAL_ERROR;
    Pose final_pose;

private:
    // Every callback may arrive at a new x; the loads and stiffness are evaluated together.
    void update(const Number* x, bool new_x) {
        if (!new_x && evaluated_) return;
        GenVector dx = Eigen::Map<const Eigen::VectorXd>(x, n_);
        loads_.at(loads_.displaced(start_, dx), moment_Nm_, at_, true);
        evaluated_ = true;
    }

    const GeneralizedLoads& loads_;
    Pose start_;
    double moment_Nm_;
    int n_;
    bool evaluated_ = false;
    GeneralizedState at_;
};

}  // namespace

IpoptOutcome minimiseWithIpopt(const GeneralizedLoads& loads, const Pose& start, double sweep_moment_Nm,
                               int max_iterations, double tolerance) {
    Ipopt::SmartPtr<EnergyNlp> nlp = new EnergyNlp(loads, start, sweep_moment_Nm);
    // Setting up an application registers all of Ipopt's options, which costs far more
    // than a small solve: each thread keeps one.
    thread_local Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
    thread_local bool initialised = false;
    IpoptOutcome out;
    if (!initialised) {
        app = IpoptApplicationFactory();
        app->Options()->SetIntegerValue("print_level", 0);
        app->Options()->SetStringValue("sb", "yes");  // no banner
        app->Options()->SetStringValue("mu_strategy", "adaptive");
        if (app->Initialize() != Ipopt::Solve_Succeeded) {
            out.status = "Ipopt failed to initialise";
            return out;
        }
        initialised = true;
    }
    app->Options()->SetIntegerValue("max_iter", max_iterations);
    app->Options()->SetNumericValue("tol", tolerance);
    const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(nlp);
    out.converged = status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
    out.pose = nlp->final_pose;
    out.iterations = Ipopt::IsValid(app->Statistics()) ? app->Statistics()->IterationCount() : 0;
    out.status = "Ipopt status " + std::to_string(static_cast<int>(status));
    return out;
}

}  // namespace ankle
