// The sweep's response (MultibodySystem::response, in its unit: deg or mm) with its exact
// first and second derivatives in every coordinate, for the barrier that bounds it over
// the neutral zone (model/tree_zone.h). A force's response is its load point's
// displacement along the axis: the point's Jacobian and curvature
// (model/tree_kinematics.h). A moment's is an angle of the z–x–y sequence, a function of
// at most two entries of the loaded body's rotation R; each column of R is a direction
// of the body, whose derivatives the kinematics give the same way.
#pragma once

#include <Eigen/Core>

#include "model/multibody_system.h"

namespace ankle {

// The response at c; adds weight·∇ to g and weight·∇² to H (n and n × n, n the
// coordinate count).
double addResponseDerivatives(const MultibodySystem& system, const Configuration& c, double weight, Eigen::VectorXd& g,
                              Eigen::MatrixXd& H);

}  // namespace ankle
