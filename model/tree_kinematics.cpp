#include "model/tree_kinematics.h"

#include <cmath>

#include "description/joint_types.h"

namespace ankle {
namespace {

// R times the rotation by the angle about the axis'th unit vector: Eigen's AngleAxis matrix
// entry for entry (its axis's diagonal entry (1 − cos) + cos), the product less the terms
// by that matrix's zero entries, which add nothing.
Eigen::Matrix3d rotatedAbout(const Eigen::Matrix3d& R, int axis, double angle) {
    const double c = std::cos(angle), s = std::sin(angle);
    const int i = (axis + 1) % 3, j = (axis + 2) % 3;
    Eigen::Matrix3d out;
    out.col(i) = R.col(i) * c + R.col(j) * s;
    out.col(j) = R.col(i) * -s + R.col(j) * c;
    out.col(axis) = R.col(axis) * ((1 - c) + c);
    return out;
}

}  // namespace

TreeKinematics::TreeKinematics(const ModelDescription& model) {
    for (const Body& b : model.bodies) body_names_.push_back(b.name);
    parent_joint_.assign(model.bodies.size(), -1);
    const int n_joints = static_cast<int>(model.joints.size());
    for (int j = 0; j < n_joints; ++j) {
        const Joint& joint = model.joints[j];
        JointInfo info;
        info.parent = bodyIndex(joint.parent);
        info.child = bodyIndex(joint.child);
        info.centre_mm =
            planarModel(model) ? Eigen::Vector3d(joint.centre_mm.x(), joint.centre_mm.y(), 0.0) : joint.centre_mm;
        joints_.push_back(info);
        parent_joint_[info.child] = j;
        first_coordinate_.push_back(static_cast<int>(mobilities_.size()));
        const std::vector<CoordinateSpec>& cs = jointTypeSpec(joint.type).coordinates;
        for (int c = 0; c < static_cast<int>(cs.size()); ++c) mobilities_.push_back({j, c, cs[c].rotation, cs[c].axis});
        // Translations outermost, then the rotations in order.
        std::vector<int> chain;
        for (int pass = 0; pass < 2; ++pass)
            for (int c = 0; c < static_cast<int>(cs.size()); ++c)
                if (cs[c].rotation == (pass == 1)) chain.push_back(first_coordinate_[j] + c);
        chain_.push_back(chain);
    }
    // Parents before children (validation guarantees a tree rooted at the fixed body).
    std::vector<bool> placed(model.bodies.size(), false);
    for (std::size_t b = 0; b < model.bodies.size(); ++b) placed[b] = model.bodies[b].fixed;
    path_.assign(model.bodies.size(), {});
    while (static_cast<int>(joint_order_.size()) < n_joints)
        for (int j = 0; j < n_joints; ++j)
            if (!placed[joints_[j].child] && placed[joints_[j].parent]) {
                joint_order_.push_back(j);
                placed[joints_[j].child] = true;
                path_[joints_[j].child] = path_[joints_[j].parent];
                for (int m : chain_[j]) path_[joints_[j].child].push_back(m);
            }
}

int TreeKinematics::bodyIndex(const std::string& name) const {
    for (int b = 0; b < static_cast<int>(body_names_.size()); ++b)
        if (body_names_[b] == name) return b;
    return -1;
}

void TreeKinematics::configure(const Eigen::VectorXd& q, Configuration& out) const {
    out.q = q;
    // Every moving body's pose is set below; the fixed ones stay at the identity.
    if (out.bodies.size() != body_names_.size()) out.bodies.assign(body_names_.size(), Pose{});
    out.axis.resize(mobilities_.size());
    out.centre.resize(mobilities_.size());
    for (int j : joint_order_) {
        const JointInfo& info = joints_[j];
        const Pose& parent = out.bodies[info.parent];
        const Eigen::Vector3d frame_origin = parent.R * info.centre_mm + parent.p_mm;
        Eigen::Vector3d t = Eigen::Vector3d::Zero();
        for (int m : chain_[j])
            if (!mobilities_[m].rotation) {
                t[mobilities_[m].axis] += q[m];
                out.axis[m] = parent.R.col(mobilities_[m].axis);
            }
        const Eigen::Vector3d child_centre = frame_origin + parent.R * t;
        Eigen::Matrix3d R = parent.R;
        for (int m : chain_[j])
            if (mobilities_[m].rotation) {
                const int axis = mobilities_[m].axis;
                out.axis[m] = R.col(axis);
                out.centre[m] = child_centre;
                R = rotatedAbout(R, axis, q[m]);
            }
        Pose& child = out.bodies[info.child];
        child.R = R;
        child.p_mm = child_centre - R * info.centre_mm;
    }
}

}  // namespace ankle
