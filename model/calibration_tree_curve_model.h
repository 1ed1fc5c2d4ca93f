// The curve model (model/calibration_curve_model.h) of a tree of bodies: the general
// statics' MultibodySystem with its forces changed in place, its sweep solved
// (model/multibody_statics.h) at the curves' points, and the response from the rest
// (description/response_quantity.h: a rotation in deg or the load point's displacement in mm).
//
// d value/dp by the implicit function theorem over the free coordinates (the held ones
// stay where they are held): Q(q, p) = 0 gives dq/dp = K⁻¹ ∂Q/∂p, K = −∂Q/∂q the
// statics' exact stiffness. ∂Q/∂p = −(∂T/∂p) ∂l/∂q for a ligament of path length l: for
// its slack length ∂T/∂l_s = −(dT/dl)·l/l_s in closed form (every registered law is a
// function of the strain l/l_s − 1 only); for a law parameter ∂T/∂p is a central
// difference of the scalar law at l (relative step 1e-6), everything else exact. The
// response is measured from the rest, which moves with p too: a rest with a regular K
// follows the same IFT; the reference configuration with every ligament strictly slack
// stays the rest for every nearby p (dq/dp = 0); a rest with a singular K otherwise (a
// direction nothing holds) is differenced, the whole rest solve at p ± h.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "model/calibration_curve_model.h"
#include "model/multibody_statics.h"
#include "model/multibody_system.h"

namespace ankle {

class TreeCurveModel final : public CurveModel {
public:
    // Every query a CurveAngle::Response at a sweep value in the load's range. Throws
    // std::invalid_argument otherwise, or for a parameter the model does not have.
    TreeCurveModel(const ModelDescription& base, const std::vector<FitParameter>& parameters,
                   const std::vector<CurveQuery>& queries);

    double startValue(const FitParameter& p) const override;
    void apply(const std::vector<double>& values) override;
    bool solve() override;
    const std::vector<double>& values() const override { return values_; }
    bool jacobian(Eigen::MatrixXd& J, bool& rest_by_rule) override;
    int sweeps() const override { return sweeps_; }
    int ruleDifferences() const override { return rule_differences_; }

private:
    const TreeEquilibrium& equilibriumOf(size_t query) const;
    bool solveOffStep(size_t point);
    // d response / dq over the free coordinates at c, in the response's unit per rad or mm.
    Eigen::RowVectorXd responseGradient(const Configuration& c) const;
    // dq_free/dp at the equilibrium q under the sweep's value; false where K is singular.
    bool freeSensitivity(const Configuration& c, double sweep, Eigen::MatrixXd& dq) const;
    bool restGradient(Eigen::RowVectorXd& g, bool& by_rule);
    bool restIsStartSlack() const;

    ModelDescription base_;
    std::vector<FitParameter> parameters_;
    MultibodySystem system_;
    FittedParameters fitted_;
    std::vector<CurveQuery> queries_;
    QueryPoints points_;
    std::vector<TreeEquilibrium> off_step_;  // per point off the load steps
    TreeSweep sweep_;
    std::vector<double> values_;
    int sweeps_ = 0;
    int rule_differences_ = 0;
};

}  // namespace ankle
