#include "model/energy_goal.h"

#include "model/anchored_load.h"
#include "model/force_elements.h"

namespace ankle {
namespace {

constexpr double kRadianScale = 1.0;  // [rad]: the rotations that the scale s measures the moment over
constexpr double kLengthScale_mm = 10.0;

}  // namespace

EnergyGoal::EnergyGoal(const GeneralizedLoads& loads, const SimTK::MobilizedBody& moving, double sweep_moment_Nm,
                       const Pose& anchor, int max_evaluations)
    : SimTK::AssemblyCondition("joint potential energy"),
      loads_(loads),
      moving_(moving),
      sweep_moment_Nm_(sweep_moment_Nm),
      anchor_(anchor),
      max_evaluations_(max_evaluations) {
    // s: the energy at the start plus what the load can do over a radian and 10 mm, so
    // that y stays above about −π where V is bounded below.
    const Vector6 w = loads_.forces().externalWrench(sweep_moment_Nm_);
    loads_.forces().evaluate(anchor_, sweep_moment_Nm_, eval_, false);
    start_Nmm_ = eval_.elastic_energy_Nmm;
    scale_Nmm_ = std::abs(start_Nmm_) + kRadianScale * w.head<3>().norm() + kLengthScale_mm * w.tail<3>().norm() + 1.0;
}

double EnergyGoal::anchoredGoal(const Pose& pose, GenVector* dgoal_du) const {
    const Vector6 w = loads_.forces().externalWrench(sweep_moment_Nm_);
    loads_.forces().evaluate(pose, sweep_moment_Nm_, eval_, false);
    const AnchoredEnergy V = anchoredEnergy(eval_, w, pose, anchor_);
    const double y = (V.value_Nmm - start_Nmm_) / scale_Nmm_;
    const double root = std::sqrt(1 + y * y);
    if (dgoal_du) dgoal_du->noalias() = (1 + y / root) * (loads_.motionMap().transpose() * V.gradient);
    return scale_Nmm_ * (y + root);
}

int EnergyGoal::calcGoal(const SimTK::State& state, SimTK::Real& goal) const {
    if (++evaluations_ > max_evaluations_) return 1;
    goal = anchoredGoal(toPose(moving_.getBodyTransform(state)), nullptr);
    return std::isfinite(goal) ? 0 : 1;
}

int EnergyGoal::calcGoalGradient(const SimTK::State& state, SimTK::Vector& gradient) const {
    const Pose pose = toPose(moving_.getBodyTransform(state));
    // dgoal/du; the Assembler's free q's (Euler angles for a free joint) need N⁻ᵀ:
    // q̇ = N u, so dgoal/dq = N⁻ᵀ dgoal/du (N is the identity for a planar joint).
    GenVector dgoal_du;
    anchoredGoal(pose, &dgoal_du);
    SimTK::Vector dEdU(state.getNU());
    dEdU = 0;
    const int u0 = moving_.getFirstUIndex(state);
    for (int i = 0; i < dgoal_du.size(); ++i) dEdU[u0 + i] = dgoal_du[i];
    const SimTK::SimbodyMatterSubsystem& matter = getMatterSubsystem();
    SimTK::Vector full(state.getNQ());
    matter.multiplyByNInv(state, true, dEdU, full);
    for (SimTK::Assembler::FreeQIndex fx(0); fx < gradient.size(); ++fx) gradient[fx] = full[getQIndexOfFreeQ(fx)];
    return dgoal_du.allFinite() ? 0 : 1;
}

}  // namespace ankle
