// The model as a function of the fitted parameters (model/calibration.h): a Simbody system
// whose forces are changed in place, solved at the curves' moments, and the exact
// sensitivity of each measured angle to the parameters.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "description/ligament_laws.h"
#include "model/ankle_system.h"
#include "model/calibration.h"
#include "model/load_sweep.h"

namespace ankle {

// The description with every slack an explicit slack_length (rest strains solved first;
// a tree model's reference strains are at its reference configuration).
// Throws std::invalid_argument when the rest strains do not solve.
ModelDescription explicitSlack(const ModelDescription& model);

// The point at which an angle (or a tree model's response) is measured.
struct CurveQuery {
    double sweep = 0;  // the sweep's value: N·m, or N for a tree model's force sweep
    CurveAngle angle = CurveAngle::Flexion;
};

// What the fit asks of the model (model/calibration.cpp): the parameters applied in place,
// the curves' points solved, their values and the exact d value/dp. makeCurveModel() picks
// the implementation by the statics the model takes (description/validate.h's
// fitsTwoBodyPath): TwoBodyCurveModel below, or TreeCurveModel
// (model/calibration_tree_curve_model.h).
class CurveModel {
public:
    virtual ~CurveModel() = default;
    virtual double startValue(const FitParameter& p) const = 0;
    // Sets the parameters in the system's forces.
    virtual void apply(const std::vector<double>& values) = 0;
    // The sweep and the points off its steps at the applied values; false if the rest or a
    // point queried did not solve.
    virtual bool solve() = 0;
    // Each query's value at the last solve(): Δθ from the rest, or the angle; for a tree
    // model its response from the rest, in the response's unit.
    virtual const std::vector<double>& values() const = 0;
    // d value/dp at the last solve() (which must have succeeded), queries × parameters;
    // false if a difference of the rest did not solve.
    virtual bool jacobian(Eigen::MatrixXd& J, bool& rest_by_rule) = 0;
    virtual int sweeps() const = 0;
    virtual int ruleDifferences() const = 0;
};

// Throws std::invalid_argument for a point outside the load range, a parameter the model
// does not have, or a query the model's statics do not measure.
std::unique_ptr<CurveModel> makeCurveModel(const ModelDescription& base, const std::vector<FitParameter>& parameters,
                                           const std::vector<CurveQuery>& queries);

// d angle [rad] / d displacement [δω; δv] of a body at `pose`, with dR = [δω]× R.
Vector6 angleGradient(CurveAngle a, const Pose& pose);

// What both curve models share: the fitted parameters' current values and each ligament's
// law parameters, applied in place to a model's forces (JointForces or MultibodyForces,
// which both take setSlackLength and setLigamentLaw), and the tension's derivative.
class FittedParameters {
public:
    // Throws std::invalid_argument for a parameter the model does not have. Keeps references
    // to both: they must outlive it.
    FittedParameters(const ModelDescription& base, const std::vector<FitParameter>& parameters);

    double startValue(const FitParameter& p) const;
    template <class Forces>
    void apply(const std::vector<double>& values, Forces& forces) {
        values_ = values;
        std::vector<bool> law_changed(base_.ligaments.size(), false);
        for (size_t k = 0; k < parameters_.size(); ++k) {
            const FitParameter& p = parameters_[k];
            if (p.isSlack()) forces.setSlackLength(p.ligament, values[k]);
            else {
                laws_[p.ligament].set(p.name, values[k]);
                law_changed[p.ligament] = true;
            }
        }
        for (size_t i = 0; i < law_changed.size(); ++i)
            if (law_changed[i])
                forces.setLigamentLaw(static_cast<int>(i), makeLigamentLaw(base_.ligaments[i].law, laws_[i]));
    }
    const std::vector<double>& values() const { return values_; }
    // ∂T/∂p_k of parameter k's ligament at length l with slack l_s and dT/dl: for the slack
    // length −(dT/dl)·l/l_s in closed form (every registered law is a function of the strain
    // l/l_s − 1 only); for a law parameter a central difference of the scalar law at l
    // (relative step 1e-6).
    double tensionDerivative(size_t k, double l_mm, double slack_mm, double stiffness_N_mm) const;

private:
    const ModelDescription& base_;
    const std::vector<FitParameter>& parameters_;
    std::vector<ParameterValues> laws_;  // each ligament's current law parameters
    std::vector<double> values_;
};

// The distinct sweep values the queries are at, each snapped to the load step it is at
// (within kMomentTolerance_Nm), and per query its index among them. Throws
// std::invalid_argument for a value outside the load's range, naming it `name` [unit].
struct QueryPoints {
    QueryPoints(std::vector<CurveQuery>& queries, const Load& load, const std::string& name, const std::string& unit);
    std::vector<double> sweep;
    std::vector<int> steps;  // a load step's index, or −1: solved off the steps
    std::vector<size_t> of_query;
};

class TwoBodyCurveModel final : public CurveModel {
public:
    // Throws std::invalid_argument for a moment outside the load range or a parameter the
    // model does not have.
    TwoBodyCurveModel(const ModelDescription& base, const std::vector<FitParameter>& parameters,
                      const std::vector<CurveQuery>& queries);

    double startValue(const FitParameter& p) const override;
    void apply(const std::vector<double>& values) override;
    bool solve() override;
    const std::vector<double>& values() const override { return values_deg_; }
    bool jacobian(Eigen::MatrixXd& J, bool& rest_by_rule) override;
    int sweeps() const override { return sweeps_; }
    int ruleDifferences() const override { return rule_differences_; }

private:
    const Equilibrium& equilibriumOf(size_t query) const;
    bool solveOffStep(size_t moment);
    Eigen::MatrixXd poseSensitivity(const Pose& pose, double M);
    Vector6 wrenchDerivative(const Pose& pose, int k);
    bool restRuleGradient(Eigen::MatrixXd& g);
    bool restIsStartInside() const;

    ModelDescription base_;
    std::vector<FitParameter> parameters_;
    AnkleSystem system_;
    FittedParameters fitted_;
    std::vector<CurveQuery> queries_;
    QueryPoints points_;
    std::vector<Equilibrium> off_step_;  // per point off the load steps
    SweepResult sweep_;
    std::vector<double> values_deg_;
    int sweeps_ = 0;
    int rule_differences_ = 0;
};

}  // namespace ankle
