// A response table (app/response_table.h) as Python data: the numbers of every load step as
// one 2D float array (a column per response.csv column, NaN in the text columns), the text
// columns as lists of str, and the rest location's row as a dict.
#pragma once

#include <pybind11/pybind11.h>

#include "app/response_table.h"

namespace ankle::python {

// {"columns": [str], "numbers": ndarray (steps × columns), "texts": {column: [str]},
//  "rest": {column: float or str}}
pybind11::dict responseArrays(const ResponseTable& table);

}  // namespace ankle::python
