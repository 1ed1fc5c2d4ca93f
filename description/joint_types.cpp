#include "description/joint_types.h"

namespace ankle {

const std::vector<JointTypeSpec>& jointTypes() {
    static const std::vector<JointTypeSpec> types = {
        {JointType::Planar,
         "planar",
         "Planar",
         "θ about z, x, y",
         true,
         {},
         "the moving body rotates about z and translates along x and y; z coordinates are dropped"},
        {JointType::Free,
         "free",
         "Free",
         "rotation (quaternion), x, y, z",
         false,
         {"inversion_deg", "internal_rotation_deg", "z_mm"},
         "all six degrees of freedom"},
    };
    return types;
}

const JointTypeSpec& jointTypeSpec(JointType type) {
    for (const JointTypeSpec& t : jointTypes())
        if (t.type == type) return t;
    return jointTypes().front();  // unreachable: the table covers the enum
}

const JointTypeSpec* findJointType(const std::string& name) {
    for (const JointTypeSpec& t : jointTypes())
        if (t.name == name) return &t;
    return nullptr;
}

std::string jointTypeNames() {
    std::string s;
    const auto& types = jointTypes();
    for (size_t i = 0; i < types.size(); ++i)
        s += (i == 0 ? "" : i + 1 == types.size() ? " or " : ", ") + ("'" + types[i].name + "'");
    return s;
}

std::string jointTypesMarkdown() {
    std::string t = "| `type` | Simbody mobilizer | coordinates | reported beyond theta, x, y | meaning |\n";
    t += "|---|---|---|---|---|\n";
    for (const JointTypeSpec& j : jointTypes()) {
        std::string extra;
        for (const std::string& e : j.extra_reported) extra += (extra.empty() ? "`" : ", `") + e + "`";
        t += "| `" + j.name + "` | `MobilizedBody::" + j.mobilizer + "` | " + j.coordinates + " | " +
             (extra.empty() ? "none" : extra) + " | " + j.doc + " |\n";
    }
    return t;
}

}  // namespace ankle
