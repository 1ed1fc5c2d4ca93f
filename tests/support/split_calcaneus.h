// A two-body ankle's talus_calcaneus as two bodies, for the tests that compare the tree
// statics with the two-body path.
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "description/description.h"

namespace ankle::test {

// A two-body ankle's talus_calcaneus as two bodies, the calcaneus on a `subtalar` joint of
// `type` at `centre_mm`; the ligaments named in `calcaneal` attach to the calcaneus, every
// other point to the talus, and the load acts on the calcaneus.
inline ModelDescription withCalcaneus(ModelDescription m, JointType type, const Eigen::Vector3d& centre_mm,
                                      const std::vector<std::string>& calcaneal) {
    m.bodies[1].name = "talus";
    m.bodies.push_back({"calcaneus", false, 0});
    m.joints.front().child = "talus";
    Joint sub;
    sub.name = "subtalar";
    sub.type = type;
    sub.parent = "talus";
    sub.child = "calcaneus";
    sub.centre_mm = centre_mm;
    m.joints.push_back(sub);
    for (Ligament& l : m.ligaments) {
        const bool on_calcaneus = std::find(calcaneal.begin(), calcaneal.end(), l.name) != calcaneal.end();
        for (Attachment* a : {&l.origin, &l.insertion})
            if (a->body == "talus_calcaneus") a->body = on_calcaneus ? "calcaneus" : "talus";
    }
    for (ContactPair& c : m.contacts)
        for (Sphere* s : {&c.first, &c.second})
            if (s->body == "talus_calcaneus") s->body = "talus";
    m.load.body = "calcaneus";
    return m;
}

}  // namespace ankle::test
