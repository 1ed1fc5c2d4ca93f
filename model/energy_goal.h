// The Assembler's goal for statics: the total potential energy of the joint, with its
// analytic gradient (minus the generalized forces), so that Simbody's Assembler finds
// the equilibrium as the energy minimum.
#pragma once

#include <Simbody.h>

#include "model/generalized_loads.h"

namespace ankle {

class EnergyGoal : public SimTK::AssemblyCondition {
public:
    EnergyGoal(const GeneralizedLoads& loads, const SimTK::MobilizedBody& moving, double sweep_moment_Nm)
        : SimTK::AssemblyCondition("joint potential energy"), loads_(loads), moving_(moving),
          sweep_moment_Nm_(sweep_moment_Nm) {}

    int calcGoal(const SimTK::State& state, SimTK::Real& goal) const override;
    int calcGoalGradient(const SimTK::State& state, SimTK::Vector& gradient) const override;

private:
    const GeneralizedLoads& loads_;
    SimTK::MobilizedBody moving_;
    double sweep_moment_Nm_;
    mutable GeneralizedState at_;
};

}  // namespace ankle
