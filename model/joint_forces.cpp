#include "model/joint_forces.h"

#include <Eigen/Geometry>
#include <atomic>

#include "description/joint_types.h"
#include "description/validate.h"

namespace ankle {
namespace {

constexpr double kNmmPerNm = 1000.0;

Eigen::Matrix3d cross(const Eigen::Vector3d& v) {
    Eigen::Matrix3d m;
    m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
    return m;
}

bool onFixed(const ModelDescription& model, const std::string& body) {
    for (const Body& b : model.bodies)
        if (b.name == body) return b.fixed;
    return false;
}

}  // namespace

std::uint64_t JointForces::nextGeneration() {
    static std::atomic<std::uint64_t> counter{0};
    return ++counter;
}

Pose Pose::displaced(const Vector6& d) const {
    Pose out;
    const Eigen::Vector3d w = d.head<3>();
    const double angle = w.norm();
    const Eigen::Matrix3d dR =
        angle > 0 ? Eigen::AngleAxisd(angle, w / angle).toRotationMatrix() : Eigen::Matrix3d::Identity();
    out.R = dR * R;
    out.p_mm = p_mm + d.tail<3>();
    return out;
}

JointForces::JointForces(const ModelDescription& model) {
    if (!model.joints.empty()) joint_type_ = model.joints.front().type;
    sweep_axis_ = model.load.sweep_axis.normalized();
    constant_moment_Nmm_ = kNmmPerNm * model.load.constant_moment_Nm;
    constant_force_N_ = model.load.constant_force_N;

    for (const Ligament& l : model.ligaments) {
        CentralElement e;
        e.name = l.name;
        e.kind = ElementKind::Ligament;
        const bool origin_fixed = onFixed(model, l.origin.body);
        e.on_fixed_mm = projected(model, origin_fixed ? l.origin.point_mm : l.insertion.point_mm);
        e.on_moving_mm = projected(model, origin_fixed ? l.insertion.point_mm : l.origin.point_mm);
        e.law = makeLigamentLaw(l.law, l.parameters);
        e.slack_mm = slackLength(model, l);
        elements_.push_back(e);
    }
    ligament_count_ = static_cast<int>(elements_.size());
    for (const ContactPair& c : model.contacts) {
        CentralElement e;
        e.name = c.name;
        e.kind = ElementKind::Contact;
        const bool first_fixed = onFixed(model, c.first.body);
        e.on_fixed_mm = projected(model, first_fixed ? c.first.centre_mm : c.second.centre_mm);
        e.on_moving_mm = projected(model, first_fixed ? c.second.centre_mm : c.first.centre_mm);
        e.hertz = HertzLaw::sphereSphere(c.ballInSocket(), c.first.radius_mm, c.second.radius_mm, c.first.E_MPa,
                                         c.first.nu, c.second.E_MPa, c.second.nu);
        elements_.push_back(e);
    }
}

Vector6 JointForces::externalWrench(double sweep_moment_Nm) const {
    Vector6 w;
    w.head<3>() = kNmmPerNm * sweep_moment_Nm * sweep_axis_ + constant_moment_Nmm_;
    w.tail<3>() = constant_force_N_;
    return w;
}

void JointForces::evaluate(const Pose& pose, double sweep_moment_Nm, ForceEvaluation& out, bool with_derivative) const {
    out.wrench = externalWrench(sweep_moment_Nm);
    out.dwrench.setZero();
    out.elastic_energy_Nmm = 0;
    for (const CentralElement& e : elements_) {
        const Eigen::Vector3d r = pose.R * e.on_moving_mm;  // moment arm from the moving origin
        const Eigen::Vector3d d = r + pose.p_mm - e.on_fixed_mm;
        const double l = d.norm();
        const LawValue v = e.at(l);
        if (v.tension_N == 0 && v.stiffness_N_mm == 0) continue;
        const Eigen::Vector3d u = d / l;
        const Eigen::Vector3d f = -v.tension_N * u;  // on the moving point
        out.wrench.head<3>() += r.cross(f);
        out.wrench.tail<3>() += f;
        out.elastic_energy_Nmm += v.energy_Nmm;
        if (!with_derivative) continue;
        // df/dx = a I + b u uᵀ at the moving point, carried to the displacement [δω; δv]
        // (δx = δω × r + δv); every block is then a rank-one update.
        const double a = -v.tension_N / l;
        const double b = -a - v.stiffness_N_mm;
        const Eigen::Vector3d w = r.cross(u);
        const Eigen::Matrix3d rx = cross(r);
        Eigen::Matrix3d dtau_dw = r * f.transpose() - a * r * r.transpose() + b * w * w.transpose();
        dtau_dw.diagonal().array() += a * r.squaredNorm() - f.dot(r);
        out.dwrench.block<3, 3>(0, 0) += dtau_dw;
        out.dwrench.block<3, 3>(0, 3) += a * rx + b * w * u.transpose();
        out.dwrench.block<3, 3>(3, 0) += -a * rx + b * u * w.transpose();
        Eigen::Matrix3d K = b * u * u.transpose();
        K.diagonal().array() += a;
        out.dwrench.block<3, 3>(3, 3) += K;
    }
}

ElementReport elementReport(ElementKind kind, double measure_mm, const LawValue& v, double slack_mm,
                            const HertzLaw& hertz) {
    ElementReport r;
    r.length_mm = measure_mm;
    r.energy_Nmm = v.energy_Nmm;
    if (kind == ElementKind::Ligament) {
        r.strain = (r.length_mm - slack_mm) / slack_mm;
        r.force_N = v.tension_N;
    } else {
        r.penetration_mm = std::max(0.0, hertz.penetration(r.length_mm));
        r.force_N = std::abs(v.tension_N);
    }
    return r;
}

ElementReport JointForces::report(const CentralElement& e, const Pose& pose) const {
    const double d = e.distance(pose);
    return elementReport(e.kind, d, e.at(d), e.slack_mm, e.hertz);
}

double JointForces::loadPotential(const Pose& pose, double sweep_moment_Nm) const {
    const Eigen::AngleAxisd aa(pose.R);
    const Eigen::Vector3d phi = aa.angle() * aa.axis();
    const Vector6 w = externalWrench(sweep_moment_Nm);
    return -w.head<3>().dot(phi) - w.tail<3>().dot(pose.p_mm);
}

}  // namespace ankle
