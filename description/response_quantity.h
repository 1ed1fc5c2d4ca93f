// What a study measures a model in: the quantity its load sweep's response is (the change
// from the rest location that the study's curves and the error metric, and its unit,
// `error_deg` or `error_mm`, are in), and the coordinates its rest locations and neutral
// zones are recorded in.
#pragma once

#include <string>
#include <vector>

#include "description/description.h"

namespace ankle {

struct ResponseQuantity {
    // What of the loaded body's motion it is: its rotation about z, x or y (the angles of the
    // z–x–y sequence), or its load point's displacement along the force.
    enum class Motion { Flexion, Inversion, InternalRotation, Displacement };
    std::string name;  // "dtheta"
    std::string unit;  // "deg" for a rotation, "mm" for a displacement
    Motion motion = Motion::Flexion;
    std::string column() const { return name + "_" + unit; }  // "dtheta_deg"
    // Whether a positive sweep value moves the response up: a force's always (the response is
    // the displacement along it); a moment's where its axis points along the rotation's own
    // (z, x or y: the angle grows with a rotation about that axis).
    bool risesWithLoad(const Load& load) const;
};

// The two-body path's response is the flexion's change (`dtheta_deg`) whatever the axis;
// the general path's is the loaded body's rotation about the moment's axis (`dtheta_deg`,
// `dinversion_deg`, `dinternal_rotation_deg`) or the load point's displacement along the
// force's (`displacement_mm`).
ResponseQuantity sweepResponse(const ModelDescription& model);
// The general path's, from the load alone.
ResponseQuantity generalResponse(const Load& load);

// The two-body path's are the joint type's reported columns (theta_deg, x_mm, y_mm, then
// its extra_reported); the general path's every joint's coordinates as the model names
// them (`talocrural.theta_deg`).
std::vector<std::string> recordedCoordinates(const ModelDescription& model);

}  // namespace ankle
