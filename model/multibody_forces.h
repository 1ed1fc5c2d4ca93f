// The forces of a tree of bodies — ligament paths, contacts and the external load — as
// generalized forces in the joints' coordinates, with their exact stiffness, through the
// derivatives of model/tree_kinematics.h.
//
// Every element's energy is a scalar law E(m) of one measure m of the configuration: a
// ligament's path length (the sum of its segments), a sphere pair's centre distance, a
// sphere's signed distance from a plane (model/force_laws.h: the tension is dE/dm, the
// stiffness d²E/dm²). Then Q = −E′ ∂m/∂q and K = E″ ∇m ∇mᵀ + E′ ∂²m/∂q², where ∂²m holds
// the path's curvature terms ((I − u uᵀ)/l per segment) and the joints' second
// derivatives. Units: mm, N, N·mm; rotations in radians.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "description/description.h"
#include "description/ligament_laws.h"
#include "model/force_laws.h"
#include "model/joint_forces.h"
#include "model/tree_kinematics.h"

namespace ankle {

struct BodyPoint {
    int body = 0;
    Eigen::Vector3d local_mm = Eigen::Vector3d::Zero();  // in the body's frame
};

struct MultibodyElement {
    std::string name;
    ElementKind kind = ElementKind::Ligament;
    ContactGeometry geometry = ContactGeometry::SpherePair;  // when kind == Contact
    // A ligament's path (origin, via points, insertion), a sphere pair's two centres, or a
    // sphere's centre then the plane's point.
    std::vector<BodyPoint> points;
    Eigen::Vector3d normal_local = Eigen::Vector3d::Zero();  // the plane's unit normal, in points[1]'s body
    LigamentLaw law{};
    double slack_mm = 0;
    HertzLaw hertz{};

    // Measured along its points' segments (a ligament, a sphere pair), not across a plane.
    bool isPath() const { return !(kind == ElementKind::Contact && geometry == ContactGeometry::SpherePlane); }
    LawValue at(double measure) const {
        return kind == ElementKind::Ligament ? lawAt(law, measure, slack_mm) : hertz.at(measure);
    }
};

// The generalized forces and stiffness of all the coordinates.
struct MultibodyLoads {
    Eigen::VectorXd Q;  // [N·mm for a rotation, N for a translation]
    Eigen::MatrixXd K;  // −dQ/dq (filled on request)
};

class MultibodyForces {
public:
    MultibodyForces(const ModelDescription& model, const TreeKinematics& kinematics);

    const std::vector<MultibodyElement>& elements() const { return elements_; }
    int ligamentCount() const { return ligament_count_; }
    int loadedBody() const { return loaded_body_; }
    const Eigen::Vector3d& sweepAxis() const { return sweep_axis_; }  // unit
    bool forceSweep() const { return force_sweep_; }
    const Eigen::Vector3d& loadPoint() const { return load_point_mm_; }
    const Eigen::Vector3d& constantMoment() const { return constant_moment_Nmm_; }  // [N·mm]
    const Eigen::Vector3d& constantForce() const { return constant_force_N_; }      // at the loaded body's origin

    // Whether the external loads have a potential: a force of fixed direction always (−F·x);
    // a moment of fixed direction only along the plane's normal in a planar model, where
    // the loaded body's rotations add (in 3D they do not commute).
    bool loadsHavePotential() const;
    // That potential [N·mm] at the configuration under the sweep's value (N·m or N).
    double loadPotential(const Configuration& c, double sweep) const;

    // Q and (when asked) K at the configuration under the sweep's value (N·m or N).
    void evaluate(const Configuration& c, double sweep, MultibodyLoads& out, bool with_stiffness) const;
    // ∂Q/∂sweep at the configuration (into out.Q; out.K untouched). Q is linear in the
    // sweep: Q(s1) = Q(s0) + (s1 − s0)·∂Q/∂s.
    void sweepDerivative(const Configuration& c, MultibodyLoads& out) const;

    // Ligament i's slack length [mm] and law, changed in place by a calibration's parameters
    // (model/calibration_tree_curve_model.h) and by the solves that find the slack lengths
    // with the configuration (model/tree_rest_strain.h).
    void setSlackLength(int ligament, double slack_mm) { elements_[ligament].slack_mm = slack_mm; }
    void setLigamentLaw(int ligament, const LigamentLaw& law) { elements_[ligament].law = law; }

    // The element's measure at the configuration: path length, centre distance or signed distance.
    double measure(const MultibodyElement& e, const Configuration& c) const;
    // Element i's measure's derivatives over every coordinate: out.Q = −∂m/∂q and
    // out.K = ∂²m/∂q², the forces and stiffness of a unit tension at zero stiffness (what
    // the neutral zone's constraints m ≤ limit are differentiated by).
    void measureDerivatives(std::size_t i, const Configuration& c, MultibodyLoads& out) const;
    ElementReport report(const MultibodyElement& e, const Configuration& c) const;
    // ∂m/∂q over every coordinate (resized to them) of the element's measure.
    void measureGradient(const MultibodyElement& e, const Configuration& c, Eigen::VectorXd& grad) const;
    // A point of the model in the fixed frame.
    Eigen::Vector3d location(const BodyPoint& p, const Configuration& c) const {
        return c.bodies[p.body].toFixed(p.local_mm);
    }

private:
    // A path's workspaces over its k coordinates, fixed-size for a few; its points' motions
    // in Dim = 3 coordinates, or in the plane's 2 in a planar model (tree_kinematics.h).
    template <int Dim, int N>
    struct PathWork {
        explicit PathWork(Eigen::Index k = 0) : prev(Dim, k), cur(Dim, k), D(Dim, k), grad(k), K(k, k) {}
        Eigen::Matrix<double, Dim, N> prev, cur, D;  // ∂x/∂q at the last point and this one, their difference
        Eigen::Matrix<double, N, 1> grad;            // ∂m/∂q
        Eigen::Matrix<double, N, N> K;
    };
    // An element's share of the coordinates: those that move any of its points (the union
    // of their paths), where each point's path coordinates sit among them, and the
    // workspaces its derivatives are assembled in (over those coordinates alone, then
    // added into Q and K), sized once.
    struct ElementWork {
        std::vector<int> coordinates;           // ascending
        int first = -1;                         // the first where they are consecutive
        std::vector<std::vector<int>> columns;  // per point: path(body)[k]'s index in coordinates
        std::vector<Matrix3X> J;                // per point: ∂x/∂q
        Matrix3X Jn, D;
        Eigen::VectorXd grad;  // ∂m/∂q
        Eigen::MatrixXd K;
        PathWork<3, Eigen::Dynamic> path;  // for more coordinates than the fixed sizes
        // The path at the configuration last measured: its points, its segments'
        // directions and lengths, its length and the law's value there.
        std::vector<Eigen::Vector3d> xs, us;
        std::vector<double> ls;
        double m = 0;
        LawValue v;
    };
    ElementWork workFor(const MultibodyElement& e) const;
    // The path's points, segments and length at the configuration, into w.
    void measurePath(const MultibodyElement& e, ElementWork& w, const Configuration& c) const;
    // The path's share of Q and K from its measured geometry under the law's value v.
    void addPath(const MultibodyElement& e, ElementWork& w, const Configuration& c, const LawValue& v,
                 MultibodyLoads& out, bool with_stiffness) const;
    // The path's derivatives in Dim coordinates (2 in a planar model), in a workspace of its size.
    template <int Dim>
    void assembleSized(const MultibodyElement& e, ElementWork& w, const Configuration& c, const LawValue& v,
                       MultibodyLoads& out, bool with_stiffness) const;
    template <int Dim, class Work>
    void assemblePath(const MultibodyElement& e, const ElementWork& w, const Configuration& c, const LawValue& v,
                      Work&& b, MultibodyLoads& out, bool with_stiffness) const;
    void addSpherePlane(const MultibodyElement& e, ElementWork& w, const Configuration& c, MultibodyLoads& out,
                        bool with_stiffness, const LawValue* unit = nullptr) const;
    // Q −= T ∂m/∂q and K += the element's K (grad and K over its coordinates), into all.
    template <class Grad, class Stiffness>
    void scatter(const ElementWork& w, double tension_N, const Grad& grad, const Stiffness& K, MultibodyLoads& out,
                 bool with_stiffness) const;
    // A moment [N·mm] on the loaded body, constant in the fixed frame.
    void addMoment(const Eigen::Vector3d& M, const Configuration& c, MultibodyLoads& out, bool with_stiffness) const;
    // A force [N] at a point of a body, constant in the fixed frame.
    void addForce(int body, const Eigen::Vector3d& x, const Eigen::Vector3d& F, const Configuration& c,
                  MultibodyLoads& out, bool with_stiffness) const;

    const TreeKinematics& kinematics_;
    std::vector<MultibodyElement> elements_;  // ligaments first, then contacts
    bool planar_ = false;                     // every point and motion in the x–y plane (description/joint_types.h)
    int ligament_count_ = 0;
    int loaded_body_ = 0;
    bool force_sweep_ = false;
    Eigen::Vector3d sweep_axis_;
    Eigen::Vector3d load_point_mm_;
    Eigen::Vector3d constant_moment_Nmm_;
    Eigen::Vector3d constant_force_N_;
    mutable std::vector<ElementWork> work_;  // per element
    mutable Matrix3X J_load_;                // 3 × n
};

}  // namespace ankle
