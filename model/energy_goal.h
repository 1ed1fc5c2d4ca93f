// The Assembler's goal for statics: the total potential energy of the joint, with its
// analytic gradient, so that Simbody's Assembler finds the equilibrium as the energy
// minimum.
//
// A constant 3D moment has no potential, so the energy V is that of the load anchored at
// the start pose (model/anchored_load.h; exact for a planar joint, up to a constant),
// passed through the positive,
// increasing map s·(y + √(1 + y²)), y = (V − V(P0))/s: it has V's minimisers and stays
// positive, as the Assembler requires of a goal (it rejects a negative one and stops at
// once on one below its tolerance squared).
#pragma once

#include <Simbody.h>

#include "model/generalized_loads.h"

namespace ankle {

class EnergyGoal : public SimTK::AssemblyCondition {
public:
    // `anchor`: the pose the Assembler starts from, where the load's potential is anchored.
    // After `max_evaluations` goal evaluations it reports that it cannot evaluate, which
    // ends the Assembler's optimiser (the Assembler has no iteration limit of its own).
    EnergyGoal(const GeneralizedLoads& loads, const SimTK::MobilizedBody& moving, double sweep_moment_Nm,
               const Pose& anchor, int max_evaluations);

    int calcGoal(const SimTK::State& state, SimTK::Real& goal) const override;
    int calcGoalGradient(const SimTK::State& state, SimTK::Vector& gradient) const override;

private:
    // The goal and its gradient with respect to the mobilities.
    double anchoredGoal(const Pose& pose, GenVector* dgoal_du) const;

    const GeneralizedLoads& loads_;
    SimTK::MobilizedBody moving_;
    double sweep_moment_Nm_;
    Pose anchor_;
    double scale_Nmm_ = 1;  // s
    double start_Nmm_ = 0;  // V(P0)
    int max_evaluations_;
    mutable int evaluations_ = 0;
    mutable ForceEvaluation eval_;
};

}  // namespace ankle
