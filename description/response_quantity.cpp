#include "description/response_quantity.h"

#include "description/joint_types.h"
#include "description/validate.h"

namespace ankle {

ResponseQuantity sweepResponse(const ModelDescription& model) {
    if (fitsTwoBodyPath(model)) return {"dtheta", "deg", ResponseQuantity::Motion::Flexion};
    return generalResponse(model.load);
}

bool ResponseQuantity::risesWithLoad(const Load& load) const {
    switch (motion) {
        case Motion::Displacement: return true;
        case Motion::Inversion: return load.sweep_axis.x() >= 0;
        case Motion::InternalRotation: return load.sweep_axis.y() >= 0;
        case Motion::Flexion: break;
    }
    return load.sweep_axis.z() >= 0;
}

ResponseQuantity generalResponse(const Load& load) {
    using Motion = ResponseQuantity::Motion;
    if (load.force_sweep) return {"displacement", "mm", Motion::Displacement};
    if (load.sweep_axis.x() != 0) return {"dinversion", "deg", Motion::Inversion};
    if (load.sweep_axis.y() != 0) return {"dinternal_rotation", "deg", Motion::InternalRotation};
    return {"dtheta", "deg", Motion::Flexion};
}

std::vector<std::string> recordedCoordinates(const ModelDescription& model) {
    std::vector<std::string> out;
    if (fitsTwoBodyPath(model)) {
        out = {"theta_deg", "x_mm", "y_mm"};
        for (const std::string& e : jointTypeSpec(model.joints.front().type).extra_reported) out.push_back(e);
        return out;
    }
    for (size_t j = 0; j < model.joints.size(); ++j) {
        const JointTypeSpec& type = jointTypeSpec(model.joints[j].type);
        for (size_t k = 0; k < type.coordinates.size(); ++k)
            out.push_back(coordinateName(model, static_cast<int>(j), static_cast<int>(k)) + "_" +
                          type.coordinates[k].unit());
    }
    return out;
}

}  // namespace ankle
