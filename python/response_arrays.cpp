#include "python/response_arrays.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <limits>

namespace py = pybind11;

namespace ankle::python {

py::dict responseArrays(const ResponseTable& table) {
    const size_t rows = table.points.size(), cols = table.columns.size();
    py::array_t<double> numbers({rows, cols});
    auto w = numbers.mutable_unchecked<2>();
    py::dict texts;
    for (size_t c = 0; c < cols; ++c) {
        const bool is_text = !table.rest.empty() ? table.rest[c].is_text : rows > 0 && table.points[0][c].is_text;
        py::list text_column;
        for (size_t r = 0; r < rows; ++r) {
            const Cell& cell = table.points[r][c];
            w(r, c) = cell.is_text ? std::numeric_limits<double>::quiet_NaN() : cell.number;
            if (is_text) text_column.append(cell.text);
        }
        if (is_text) texts[py::str(table.columns[c])] = text_column;
    }
    py::dict rest;
    for (size_t c = 0; c < cols && c < table.rest.size(); ++c) {
        const Cell& cell = table.rest[c];
        if (cell.is_text) rest[py::str(table.columns[c])] = cell.text;
        else rest[py::str(table.columns[c])] = cell.number;
    }
    // As response.json's neutral_zone: [lo, hi] per coordinate, None when unbounded.
    py::dict zone;
    for (const ZoneRange& r : table.neutral_zone)
        zone[py::str(r.name)] = table.neutral_zone_bounded ? py::object(py::make_tuple(r.lo, r.hi)) : py::none();
    py::dict out;
    out["neutral_zone"] = zone;
    out["columns"] = table.columns;
    out["numbers"] = numbers;
    out["texts"] = texts;
    out["rest"] = rest;
    return out;
}

}  // namespace ankle::python
