// The poses of a tree of bodies from its joints' coordinates, and the first and second
// derivatives of a point, a direction or a body's rotation with respect to them: what the
// general statics (model/multibody_forces.h) differentiate the energy through.
//
// The coordinates are those of description/joint_types.h, joint by joint (rotations in
// radians, translations in mm). A joint moves its child relative to its parent's frame at
// the joint's centre: translations along the parent's axes, then its rotations in order,
// each about its axis as the earlier ones left it, about the child's centre (Simbody's
// Planar and Pin exactly; a Free joint's rotation as the z–x–y angles). A point of a body
// is moved by every coordinate on the path from the fixed body to its body, the outermost
// first: for l before i on that path, ∂²x/∂q_l∂q_i = a_l × ∂x/∂q_i when l rotates about
// a_l, zero when it translates, and the same for l = i. The fixed body is the frame of
// everything (mm).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross(), which the templates below use
#include <string>
#include <vector>

#include "description/description.h"
#include "model/joint_forces.h"

namespace ankle {

using Matrix3X = Eigen::Matrix<double, 3, Eigen::Dynamic>;

struct Mobility {
    int joint = 0;
    int coordinate = 0;  // in its joint type's coordinates
    bool rotation = false;
    int axis = 0;
};

// Every body's pose and every coordinate's axis at one configuration.
struct Configuration {
    Eigen::VectorXd q;
    std::vector<Pose> bodies;             // in the fixed body's frame
    std::vector<Eigen::Vector3d> axis;    // per coordinate: rotation axis or translation direction
    std::vector<Eigen::Vector3d> centre;  // per coordinate: the rotation's centre
};

class TreeKinematics {
public:
    explicit TreeKinematics(const ModelDescription& model);

    int coordinateCount() const { return static_cast<int>(mobilities_.size()); }
    int bodyCount() const { return static_cast<int>(parent_joint_.size()); }
    // -1 for an unknown name.
    int bodyIndex(const std::string& name) const;
    const std::vector<Mobility>& mobilities() const { return mobilities_; }
    // The first coordinate of joint j (its coordinates are consecutive).
    int firstCoordinate(int joint) const { return first_coordinate_[joint]; }
    // The coordinates moving body b, outermost first.
    const std::vector<int>& path(int body) const { return path_[body]; }

    void configure(const Eigen::VectorXd& q, Configuration& out) const;

    // ∂x/∂q of the point x (in the fixed frame) of body b, or of a direction of it (which
    // rotates but does not translate): coordinate path(b)[k]'s derivative into J's column
    // columns[k], J's other columns left as they are. With columns = path(b) and J zeroed
    // (3 × n), the whole Jacobian; with an element's own columns, its share of it.
    // J is 3 × n, or fixed-size for an element's few coordinates. In a planar model J may
    // have 2 rows, the plane's x and y: there every rotation axis is along z and every
    // point in z = 0, so ∂x/∂q's z row vanishes.
    template <class MatrixDK>
    void jacobian(const Configuration& c, int body, const Eigen::Vector3d& x, bool direction,
                  const std::vector<int>& columns, MatrixDK& J) const;
    // Adds Σ g·∂²x/∂q∂q to H for that point or direction, from its Jacobian J, in the same
    // columns (and rows); g has J's rows.
    template <class MatrixDK, class MatrixKK>
    void addCurvature(const Configuration& c, int body, const MatrixDK& J,
                      const Eigen::Matrix<double, MatrixDK::RowsAtCompileTime, 1>& g, const std::vector<int>& columns,
                      MatrixKK& H) const;

private:
    struct JointInfo {
        int parent = 0, child = 0;
        Eigen::Vector3d centre_mm;
    };
    std::vector<JointInfo> joints_;  // parents before children
    std::vector<int> parent_joint_;  // per body: its joint's index in joints_, -1 for the fixed body
    std::vector<std::string> body_names_;
    std::vector<Mobility> mobilities_;
    std::vector<int> first_coordinate_;    // per joint of the description
    std::vector<int> joint_order_;         // the description's joint indices, parents first
    std::vector<std::vector<int>> chain_;  // per description joint: its coordinates, outermost first
    std::vector<std::vector<int>> path_;
};

template <class MatrixDK>
void TreeKinematics::jacobian(const Configuration& c, int body, const Eigen::Vector3d& x, bool direction,
                              const std::vector<int>& columns, MatrixDK& J) const {
    const std::vector<int>& path = path_[body];
    for (std::size_t k = 0; k < path.size(); ++k) {
        const int m = path[k];
        const Eigen::Vector3d& a = c.axis[m];
        if constexpr (MatrixDK::RowsAtCompileTime == 2) {
            // a = a_z ẑ: a × v = a_z (−v_y, v_x), the same products as the 3D cross product
            // less those by the vanishing z entries.
            if (mobilities_[m].rotation) {
                const Eigen::Vector2d v =
                    direction ? Eigen::Vector2d(x.head<2>()) : Eigen::Vector2d(x.head<2>() - c.centre[m].head<2>());
                J.col(columns[k]) = Eigen::Vector2d(-(a.z() * v.y()), a.z() * v.x());
            } else if (direction) J.col(columns[k]).setZero();
            else J.col(columns[k]) = a.head<2>();
        } else {
            if (mobilities_[m].rotation) J.col(columns[k]) = a.cross(direction ? x : Eigen::Vector3d(x - c.centre[m]));
            else if (direction) J.col(columns[k]).setZero();
            else J.col(columns[k]) = a;
        }
    }
}

template <class MatrixDK, class MatrixKK>
void TreeKinematics::addCurvature(const Configuration& c, int body, const MatrixDK& J,
                                  const Eigen::Matrix<double, MatrixDK::RowsAtCompileTime, 1>& g,
                                  const std::vector<int>& columns, MatrixKK& H) const {
    using VectorD = Eigen::Matrix<double, MatrixDK::RowsAtCompileTime, 1>;
    const std::vector<int>& path = path_[body];
    for (std::size_t outer = 0; outer < path.size(); ++outer) {
        const int l = path[outer];
        if (!mobilities_[l].rotation) continue;
        // g·(a_l × J_i) = (g × a_l)·J_i; in the plane g × a_z ẑ = a_z (g_y, −g_x).
        VectorD ga;
        if constexpr (VectorD::RowsAtCompileTime == 2) ga = VectorD(g.y() * c.axis[l].z(), -(g.x() * c.axis[l].z()));
        else ga = g.cross(c.axis[l]);
        const int cl = columns[outer];
        for (std::size_t inner = outer; inner < path.size(); ++inner) {
            const int ci = columns[inner];
            const double h = ga.dot(J.col(ci));
            H(cl, ci) += h;
            if (ci != cl) H(ci, cl) += h;
        }
    }
}

}  // namespace ankle
