#include "model/energy_goal.h"

#include "model/force_elements.h"

namespace ankle {

int EnergyGoal::calcGoal(const SimTK::State& state, SimTK::Real& goal) const {
    loads_.at(toPose(moving_.getBodyTransform(state)), sweep_moment_Nm_, at_, false);
    goal = at_.energy_Nmm;
    return std::isfinite(goal) ? 0 : 1;
}

int EnergyGoal::calcGoalGradient(const SimTK::State& state, SimTK::Vector& gradient) const {
    loads_.at(toPose(moving_.getBodyTransform(state)), sweep_moment_Nm_, at_, false);
    // dE/du = −Q; the Assembler's free q's need N⁻ᵀ (identity for a planar joint).
    SimTK::Vector dEdU(state.getNU());
    dEdU = 0;
    const int u0 = moving_.getFirstUIndex(state);
    for (int i = 0; i < at_.Q.size(); ++i) dEdU[u0 + i] = -at_.Q[i];
    const SimTK::SimbodyMatterSubsystem& matter = getMatterSubsystem();
    SimTK::Vector full(state.getNQ());
    matter.multiplyByNInv(state, true, dEdU, full);
    for (SimTK::Assembler::FreeQIndex fx(0); fx < gradient.size(); ++fx) gradient[fx] = full[getQIndexOfFreeQ(fx)];
    return at_.Q.allFinite() ? 0 : 1;
}

}  // namespace ankle
