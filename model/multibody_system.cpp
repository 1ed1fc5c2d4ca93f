#include "model/multibody_system.h"

#include <cmath>

#include "description/joint_types.h"
#include "model/force_elements.h"
#include "model/pose_angles.h"

namespace ankle {
namespace {

constexpr double kDegPerRad = 180.0 / M_PI;

// The Simbody side of description/joint_types.h: the mobilizer each joint type names,
// its frames at the joint's centre in both bodies.
SimTK::MobilizedBody mobilizer(JointType type, SimTK::MobilizedBody& parent, const SimTK::Body& body,
                               const SimTK::Transform& X) {
    switch (type) {
        case JointType::Planar: return SimTK::MobilizedBody::Planar(parent, X, body, X);
        case JointType::Pin: return SimTK::MobilizedBody::Pin(parent, X, body, X);
        case JointType::Weld: return SimTK::MobilizedBody::Weld(parent, X, body, X);
        case JointType::Free: break;
    }
    return SimTK::MobilizedBody::Free(parent, X, body, X);
}

// Every element of MultibodyForces and the load, as forces on the Simbody bodies: a
// path's tension at both ends of each segment, a contact's force on each surface.
class TreeForceElement : public SimTK::Force::Custom::Implementation {
public:
    TreeForceElement(const MultibodyForces& forces, const std::vector<SimTK::MobilizedBody>& bodies,
                     const double& sweep)
        : forces_(forces), bodies_(bodies), sweep_(sweep) {}

    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& F, SimTK::Vector_<SimTK::Vec3>&,
                   SimTK::Vector&) const override {
        const auto at = [&](const BodyPoint& p) {
            return bodies_[p.body].findStationLocationInGround(s, toSimTK(p.local_mm));
        };
        const auto push = [&](int body, const SimTK::Vec3& x_ground, const SimTK::Vec3& f) {
            const SimTK::MobilizedBody& b = bodies_[body];
            b.applyForceToBodyPoint(s, b.findStationAtGroundPoint(s, x_ground), f, F);
        };
        for (const MultibodyElement& e : forces_.elements()) {
            if (!e.isPath()) {
                const SimTK::Vec3 xc = at(e.points[0]), xp = at(e.points[1]);
                const SimTK::Vec3 n = bodies_[e.points[1].body].getBodyRotation(s) * toSimTK(e.normal_local);
                const double T = e.at(SimTK::dot(xc - xp, n)).tension_N;
                push(e.points[0].body, xc, -T * n);
                push(e.points[1].body, xc, T * n);  // at the centre: the normal's turning included
                continue;
            }
            std::vector<SimTK::Vec3> x;
            double m = 0;
            for (const BodyPoint& p : e.points) x.push_back(at(p));
            for (std::size_t i = 0; i + 1 < x.size(); ++i) m += (x[i + 1] - x[i]).norm();
            const double T = e.at(m).tension_N;
            for (std::size_t i = 0; i + 1 < x.size(); ++i) {
                const SimTK::Vec3 u = (x[i + 1] - x[i]).normalize();
                push(e.points[i].body, x[i], T * u);
                push(e.points[i + 1].body, x[i + 1], -T * u);
            }
        }
        const SimTK::MobilizedBody& loaded = bodies_[forces_.loadedBody()];
        if (forces_.forceSweep())
            loaded.applyForceToBodyPoint(s, toSimTK(forces_.loadPoint()), sweep_ * toSimTK(forces_.sweepAxis()), F);
        else loaded.applyBodyTorque(s, 1000.0 * sweep_ * toSimTK(forces_.sweepAxis()), F);
        loaded.applyBodyTorque(s, toSimTK(forces_.constantMoment()), F);
        loaded.applyForceToBodyPoint(s, SimTK::Vec3(0), toSimTK(forces_.constantForce()), F);
    }
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

private:
    const MultibodyForces& forces_;
    const std::vector<SimTK::MobilizedBody>& bodies_;
    const double& sweep_;
};

}  // namespace

MultibodySystem::MultibodySystem(const ModelDescription& model)
    : model_(model),
      kinematics_(model_),
      forces_(model_, kinematics_),
      response_(generalResponse(model_.load)),
      matter_(system_),
      force_subsystem_(system_) {
    const int n = kinematics_.coordinateCount();
    start_ = Eigen::VectorXd::Zero(n);
    std::vector<bool> held(n, false);
    for (const Hold& h : model_.load.holds) {
        const CoordinateRef ref = findCoordinate(model_, h.coordinate);
        const int i = kinematics_.firstCoordinate(ref.joint) + ref.coordinate;
        held[i] = true;
        start_[i] = kinematics_.mobilities()[i].rotation ? h.value / kDegPerRad : h.value;
    }
    for (int i = 0; i < n; ++i)
        if (!held[i]) free_.push_back(i);

    // Statics needs no inertia; Simbody needs some mass on a mobilized body.
    const SimTK::Body::Rigid body(SimTK::MassProperties(1, SimTK::Vec3(0), SimTK::UnitInertia(1)));
    mobilized_.assign(model_.bodies.size(), matter_.Ground());
    std::vector<bool> placed(model_.bodies.size(), false);
    for (std::size_t b = 0; b < model_.bodies.size(); ++b) placed[b] = model_.bodies[b].fixed;
    for (std::size_t done = 0; done < model_.joints.size();)
        for (const Joint& j : model_.joints) {
            const int parent = kinematics_.bodyIndex(j.parent), child = kinematics_.bodyIndex(j.child);
            if (placed[child] || !placed[parent]) continue;
            const Eigen::Vector3d c =
                planarModel(model_) ? Eigen::Vector3d(j.centre_mm.x(), j.centre_mm.y(), 0.0) : j.centre_mm;
            mobilized_[child] = mobilizer(j.type, mobilized_[parent], body, SimTK::Transform(toSimTK(c)));
            placed[child] = true;
            ++done;
        }
    SimTK::Force::Custom(force_subsystem_, new TreeForceElement(forces_, mobilized_, sweep_));
    state_ = system_.realizeTopology();
    system_.realize(state_, SimTK::Stage::Position);
}

void MultibodySystem::freeLoads(const Configuration& c, double sweep, Eigen::VectorXd& Q, Eigen::MatrixXd& K,
                                bool with_stiffness) const {
    thread_local MultibodyLoads all;
    forces_.evaluate(c, sweep, all, with_stiffness);
    const int m = static_cast<int>(free_.size());
    if (m == all.Q.size()) {
        Q = all.Q;
        if (with_stiffness) K = all.K;
        return;
    }
    Q.resize(m);
    for (int i = 0; i < m; ++i) Q[i] = all.Q[free_[i]];
    if (!with_stiffness) return;
    K.resize(m, m);
    for (int j = 0; j < m; ++j)
        for (int i = 0; i < m; ++i) K(i, j) = all.K(free_[i], free_[j]);
}

void MultibodySystem::freeSweepDerivative(const Configuration& c, Eigen::VectorXd& dQ) const {
    thread_local MultibodyLoads all;
    forces_.sweepDerivative(c, all);
    dQ.resize(static_cast<Eigen::Index>(free_.size()));
    for (std::size_t i = 0; i < free_.size(); ++i) dQ[static_cast<Eigen::Index>(i)] = all.Q[free_[i]];
}

std::vector<std::string> MultibodySystem::coordinateColumns() const {
    std::vector<std::string> out;
    for (const Mobility& m : kinematics_.mobilities()) {
        const CoordinateSpec& spec = jointTypeSpec(model_.joints[m.joint].type).coordinates[m.coordinate];
        out.push_back(coordinateName(model_, m.joint, m.coordinate) + "_" + spec.unit());
    }
    return out;
}

double MultibodySystem::coordinateValue(const Eigen::VectorXd& q, int i) const {
    return kinematics_.mobilities()[i].rotation ? kDegPerRad * q[i] : q[i];
}

double MultibodySystem::response(const Configuration& c) const {
    const Pose& loaded = c.bodies[forces_.loadedBody()];
    switch (response_.motion) {
        case ResponseQuantity::Motion::Displacement:
            return loaded.toFixed(forces_.loadPoint()).dot(forces_.sweepAxis());
        case ResponseQuantity::Motion::Inversion: return inversionDeg(loaded.R);
        case ResponseQuantity::Motion::InternalRotation: return internalRotationDeg(loaded.R);
        case ResponseQuantity::Motion::Flexion: break;
    }
    return flexionDeg(loaded.R);
}

void MultibodySystem::setSimbodyState(const Eigen::VectorXd& q) {
    Configuration c;
    kinematics_.configure(q, c);
    for (const Joint& j : model_.joints) {
        const int parent = kinematics_.bodyIndex(j.parent), child = kinematics_.bodyIndex(j.child);
        // The child's pose relative to its parent, then its mobilizer's F-to-M transform.
        const Pose& P = c.bodies[parent];
        const Pose& C = c.bodies[child];
        Pose rel;
        rel.R = P.R.transpose() * C.R;
        rel.p_mm = P.R.transpose() * (C.p_mm - P.p_mm);
        const Eigen::Vector3d centre =
            planarModel(model_) ? Eigen::Vector3d(j.centre_mm.x(), j.centre_mm.y(), 0.0) : j.centre_mm;
        Pose fm;
        fm.R = rel.R;
        fm.p_mm = rel.p_mm + rel.R * centre - centre;
        mobilized_[child].setQToFitTransform(state_, toTransform(fm));
    }
    system_.realize(state_, SimTK::Stage::Position);
}

std::vector<Pose> MultibodySystem::simbodyPoses(const Eigen::VectorXd& q) {
    setSimbodyState(q);
    std::vector<Pose> out;
    for (const SimTK::MobilizedBody& b : mobilized_) out.push_back(toPose(b.getBodyTransform(state_)));
    return out;
}

Eigen::VectorXd MultibodySystem::simbodyMobilityForces(const Eigen::VectorXd& q, double sweep) {
    sweep_ = sweep;
    setSimbodyState(q);
    state_.invalidateAllCacheAtOrAbove(SimTK::Stage::Dynamics);
    system_.realize(state_, SimTK::Stage::Dynamics);
    const SimTK::Vector_<SimTK::SpatialVec>& F = system_.getRigidBodyForces(state_, SimTK::Stage::Dynamics);
    SimTK::Vector f;
    matter_.multiplyBySystemJacobianTranspose(state_, F, f);
    Eigen::VectorXd out(f.size());
    for (int i = 0; i < f.size(); ++i) out[i] = f[i];
    return out;
}

}  // namespace ankle
