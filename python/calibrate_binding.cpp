// calibrate(): `ankle calibrate` from Python, the same reader, fit and calibration.json
// (docs/calibration.md), without files written: the fitted model and the record.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "app/calibration_json.h"
#include "app/curve_csv.h"
#include "python/bindings.h"
#include "python/model_handle.h"

namespace py = pybind11;

namespace ankle::python {

void bindCalibrate(py::module_& m) {
    m.def(
        "calibrate",
        [](const ModelHandle& handle, const std::vector<std::string>& curves, const std::string& fit, bool free_offset,
           int max_iterations) {
            const ModelDescription model = handle.description();
            std::vector<FitParameter> parameters;
            try {
                parameters = parseFitParameters(model, fit);
            } catch (const std::invalid_argument& e) {
                throw py::value_error(std::string(e.what()).substr(2));  // "fit: ..." as the parameter's name
            }
            CalibrationData data;
            CurveFileOptions options;
            options.free_offset = free_offset;
            for (const std::string& path : curves) readCurveFile(path, model, options, data);  // InputError
            CalibrationSettings settings;
            settings.max_iterations = max_iterations;
            CalibrationResult r;
            {
                py::gil_scoped_release release;
                r = calibrate(model, data, parameters, settings);
            }
            std::string names;
            for (const MeasuredCurve& c : data.curves) names += (names.empty() ? "" : ", ") + c.name;
            r.model.name = model.name + " (calibrated to " + names + ")";
            return py::make_tuple(ModelHandle(r.model), calibrationJson(r, model, data, fit, settings));
        },
        py::arg("model"), py::arg("curves"), py::arg("fit"), py::arg("free_offset"), py::arg("max_iterations"));
}

}  // namespace ankle::python
