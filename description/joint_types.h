// The one table of joint types: the name in the files, the Simbody mobilizer that
// model/ankle_system.cpp builds for it, its coordinates, and the angles and coordinates the
// results report beyond flexion, x and y.
//
// A new joint type needs: its JointType value (description/description.h), its row here,
// its mobilizer in model/ankle_system.cpp's mobilizer() (the compiler warns of a missing
// case), its row in xml/README.md's table (test_format_docs), and, only if it reports a
// coordinate other than those of `free`, that coordinate in app/response_table.cpp's
// reported() and app/study/candidate_record_json.cpp's restCoordinate().
#pragma once

#include <string>
#include <vector>

#include "description/description.h"

namespace ankle {

struct JointTypeSpec {
    JointType type;
    std::string name;       // `<joint type="...">`
    std::string mobilizer;  // the SimTK::MobilizedBody it is
    std::string coordinates;
    bool planar;  // drops z: the model is projected onto the sagittal plane
    // The rest location's and the response's extra columns, after theta_deg, x_mm, y_mm.
    std::vector<std::string> extra_reported;
    std::string doc;
};

const std::vector<JointTypeSpec>& jointTypes();
const JointTypeSpec& jointTypeSpec(JointType type);
// nullptr when no joint type has that name.
const JointTypeSpec* findJointType(const std::string& name);
// "'planar' or 'free'", for messages.
std::string jointTypeNames();
// The markdown table of the joint types, as xml/README.md shows it.
std::string jointTypesMarkdown();

}  // namespace ankle
