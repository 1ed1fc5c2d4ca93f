#include "app/model_source.h"

#include "xml/default_model.h"
#include "xml/model_reader.h"

namespace ankle {

ModelDescription loadModel(const std::string& path) {
    if (path.empty()) return readModelString(defaultModelXml(), defaultModelName());
    return readModelFile(path);
}

}  // namespace ankle
