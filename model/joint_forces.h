// The forces acting across the joint — ligaments, contacts and the external load —
// evaluated at a pose of the moving segment, with their derivatives.
//
// Everything is in the fixed segment's frame, in mm, N and N·mm. A wrench is
// [moment about the moving body's origin; force] on the moving segment, and a
// displacement is [small rotation δω; translation δv of the moving origin], both in
// the fixed frame: the convention of Simbody's spatial vectors.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "description/description.h"
#include "description/ligament_laws.h"
#include "model/force_laws.h"

namespace ankle {

using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

// The moving segment's pose in the fixed segment's frame.
struct Pose {
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    Eigen::Vector3d p_mm = Eigen::Vector3d::Zero();

    Eigen::Vector3d toFixed(const Eigen::Vector3d& point_in_moving_mm) const { return R * point_in_moving_mm + p_mm; }
    // The pose moved by a displacement [δω; δv] (rotation applied about the moving origin).
    Pose displaced(const Vector6& d) const;
};

enum class ElementKind { Ligament, Contact };

// A force along the line between a point on each segment, with a scalar law of the distance.
struct CentralElement {
    std::string name;
    ElementKind kind = ElementKind::Ligament;
    Eigen::Vector3d on_fixed_mm;   // in the fixed segment's frame
    Eigen::Vector3d on_moving_mm;  // in the moving segment's frame
    LigamentLaw law{};             // when kind == Ligament
    double slack_mm = 0;           // when kind == Ligament
    HertzLaw hertz{};              // when kind == Contact

    LawValue at(double distance_mm) const {
        return kind == ElementKind::Ligament ? lawAt(law, distance_mm, slack_mm) : hertz.at(distance_mm);
    }
    double distance(const Pose& pose) const { return (pose.toFixed(on_moving_mm) - on_fixed_mm).norm(); }
};

// What one element does at a pose.
struct ElementReport {
    double length_mm = 0;       // ligament length or contact centre distance
    double strain = 0;          // ligament: (l − l_s)/l_s
    double penetration_mm = 0;  // contact: δ
    double force_N = 0;         // ligament tension or contact normal force (≥ 0)
    double energy_Nmm = 0;
};

// What an element does at its measure (a ligament's length, a contact's centre distance or
// signed distance), where its law gives v: both statics paths report through this.
ElementReport elementReport(ElementKind kind, double measure_mm, const LawValue& v, double slack_mm,
                            const HertzLaw& hertz);

struct ForceEvaluation {
    Vector6 wrench = Vector6::Zero();   // total on the moving segment, external load included
    Matrix6 dwrench = Matrix6::Zero();  // d wrench / d displacement
    double elastic_energy_Nmm = 0;
};

class JointForces {
public:
    // Resolves the description: the joint's projection, the slack lengths, the contact laws.
    explicit JointForces(const ModelDescription& model);

    const std::vector<CentralElement>& elements() const { return elements_; }
    int ligamentCount() const { return ligament_count_; }
    const CentralElement& ligament(int i) const { return elements_[i]; }
    // Re-prestrain: set ligament i's slack length [mm].
    void setSlackLength(int i, double slack_mm) {
        elements_[i].slack_mm = slack_mm;
        generation_ = nextGeneration();
    }
    // Changes whenever the parameters may have: equal generations, equal forces (a copy
    // keeps its original's). What lets a solver reuse an evaluation.
    std::uint64_t generation() const { return generation_; }
    // Set ligament i's law (new parameter values: calibration).
    void setLigamentLaw(int i, const LigamentLaw& law) {
        elements_[i].law = law;
        generation_ = nextGeneration();
    }

    // The external load at sweep moment M [N·m]: moment [N·mm] and force [N] in the fixed frame.
    Vector6 externalWrench(double sweep_moment_Nm) const;
    // The joint's type (description/joint_types.h): what its zone is reported in.
    JointType jointType() const { return joint_type_; }

    void evaluate(const Pose& pose, double sweep_moment_Nm, ForceEvaluation& out, bool with_derivative) const;
    ElementReport report(const CentralElement& e, const Pose& pose) const;

    // The potential of the external load for the energy goal: −M·φ − F·p, with φ the
    // rotation vector of R. Exact for a planar joint, where φ = θ ẑ; a free joint's
    // minimising paths use the anchored load of model/anchored_load.h instead.
    double loadPotential(const Pose& pose, double sweep_moment_Nm) const;

private:
    std::vector<CentralElement> elements_;  // ligaments first, then contacts
    int ligament_count_ = 0;
    JointType joint_type_ = JointType::Planar;
    Eigen::Vector3d sweep_axis_;
    Eigen::Vector3d constant_moment_Nmm_;
    Eigen::Vector3d constant_force_N_;
    std::uint64_t generation_ = nextGeneration();

    static std::uint64_t nextGeneration();
};

}  // namespace ankle
