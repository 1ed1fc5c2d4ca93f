#include "model/response_derivatives.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "description/response_quantity.h"

namespace ankle {
namespace {

constexpr double kDegPerRad = 180.0 / M_PI;

// An angle [rad] as a function φ(e) of one or two entries e_a = R(row_a, col_a), with
// its first and second derivatives in them.
struct AngleOfEntries {
    int count = 0;
    int row[2] = {}, col[2] = {};
    double value = 0;
    double d[2] = {};
    double dd[2][2] = {};
};

// φ = atan2(−R(r0, c0), R(r1, c1)): with u = −e0, v = e1 and ρ = u² + v²,
// φ_u = v/ρ, φ_v = −u/ρ, φ_uu = −2uv/ρ², φ_vv = 2uv/ρ², φ_uv = (u² − v²)/ρ².
AngleOfEntries atan2Of(const Eigen::Matrix3d& R, int r0, int c0, int r1, int c1) {
    AngleOfEntries a;
    a.count = 2;
    a.row[0] = r0, a.col[0] = c0, a.row[1] = r1, a.col[1] = c1;
    const double u = -R(r0, c0), v = R(r1, c1), rho = u * u + v * v;
    a.value = std::atan2(u, v);
    a.d[0] = -v / rho;
    a.d[1] = -u / rho;
    a.dd[0][0] = -2 * u * v / (rho * rho);
    a.dd[1][1] = 2 * u * v / (rho * rho);
    a.dd[0][1] = a.dd[1][0] = -(u * u - v * v) / (rho * rho);
    return a;
}

// The angles of model/pose_angles.h, each from the entries it reads.
AngleOfEntries angleOf(ResponseQuantity::Motion motion, const Eigen::Matrix3d& R) {
    switch (motion) {
        case ResponseQuantity::Motion::Inversion: {
            // asin(R21): φ' = 1/√(1 − z²), φ'' = z/(1 − z²)^{3/2}.
            AngleOfEntries a;
            a.count = 1;
            a.row[0] = 2, a.col[0] = 1;
            const double z = std::max(-1.0, std::min(1.0, R(2, 1))), c2 = 1 - z * z;
            a.value = std::asin(z);
            a.d[0] = 1 / std::sqrt(c2);
            a.dd[0][0] = z / (c2 * std::sqrt(c2));
            return a;
        }
        case ResponseQuantity::Motion::InternalRotation: return atan2Of(R, 2, 0, 2, 2);
        case ResponseQuantity::Motion::Flexion:
        case ResponseQuantity::Motion::Displacement: break;
    }
    return atan2Of(R, 0, 1, 1, 1);
}

}  // namespace

double addResponseDerivatives(const MultibodySystem& system, const Configuration& c, double weight, Eigen::VectorXd& g,
                              Eigen::MatrixXd& H) {
    const TreeKinematics& kin = system.kinematics();
    const MultibodyForces& forces = system.forces();
    const int body = forces.loadedBody();
    const std::vector<int>& path = kin.path(body);
    const int n = kin.coordinateCount();
    const Pose& loaded = c.bodies[body];
    const ResponseQuantity::Motion motion = generalResponse(system.description().load).motion;
    if (motion == ResponseQuantity::Motion::Displacement) {
        const Eigen::Vector3d& axis = forces.sweepAxis();
        const Eigen::Vector3d x = loaded.toFixed(forces.loadPoint());
        Matrix3X J = Matrix3X::Zero(3, n);
        kin.jacobian(c, body, x, false, path, J);
        g.noalias() += weight * (J.transpose() * axis);
        kin.addCurvature(c, body, J, Eigen::Vector3d(weight * axis), path, H);
        return x.dot(axis);
    }
    const AngleOfEntries a = angleOf(motion, loaded.R);
    // ∇e_a is row `row_a` of the Jacobian of R's column `col_a`; ∇²φ = Σ φ_ab ∇e_a ∇e_bᵀ +
    // Σ φ_a ∇²e_a, the last by the column's curvature.
    Matrix3X J[2] = {Matrix3X::Zero(3, n), Matrix3X::Zero(3, n)};
    Eigen::VectorXd grad[2];
    const double scale = weight * kDegPerRad;
    for (int i = 0; i < a.count; ++i) {
        kin.jacobian(c, body, Eigen::Vector3d(loaded.R.col(a.col[i])), true, path, J[i]);
        grad[i] = J[i].row(a.row[i]).transpose();
        g.noalias() += (scale * a.d[i]) * grad[i];
        kin.addCurvature(c, body, J[i], Eigen::Vector3d(scale * a.d[i] * Eigen::Vector3d::Unit(a.row[i])), path, H);
    }
    for (int i = 0; i < a.count; ++i)
        for (int k = 0; k < a.count; ++k) H.noalias() += (scale * a.dd[i][k]) * grad[i] * grad[k].transpose();
    return kDegPerRad * a.value;
}

}  // namespace ankle
