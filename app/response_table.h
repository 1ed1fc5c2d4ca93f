// The angular response of a solved sweep as one table, the same for CSV and JSON:
// a row for the rest location and one per load step.
#pragma once

#include <string>
#include <vector>

#include "app/common/json_writer.h"
#include "model/ankle_system.h"
#include "model/load_sweep.h"
#include "model/plausibility.h"

namespace ankle {

struct Cell {
    double number = 0;
    std::string text;
    bool is_text = false;
    static Cell of(double v) { return Cell{v, {}, false}; }
    static Cell of(const std::string& s) { return Cell{0, s, true}; }
};

struct ResponseTable {
    std::vector<std::string> columns;
    std::vector<Cell> rest;
    std::vector<std::vector<Cell>> points;
    std::vector<ZoneRange> neutral_zone;  // per coordinate, named and valued as its column
    bool neutral_zone_bounded = true;     // false: written as null ranges
};

// Element values come from the system's Simbody force elements at each solved pose.
ResponseTable responseTable(AnkleSystem& system, const SweepResult& sweep);

// RFC 4180: the table's header and rows, a field quoted (a quote doubled inside) when it
// holds a comma, a quote, CR or LF, so that every CSV reader, ours included, reads it back.
std::string responseCsv(const ResponseTable& table);
std::string csvField(const std::string& text);
// An element's columns, as both statics paths' tables name them.
void appendElementColumns(std::vector<std::string>& columns, const std::string& name, ElementKind kind);
// And its cells in a row: its length, strain and force, or its penetration and force; NaN
// (an empty field) where the point did not solve.
void appendElementCells(std::vector<Cell>& row, const ElementReport& rep, ElementKind kind, bool solved);
// response.json's parts both statics paths write: a row as an object of its columns, and
// the "units" object.
void writeJsonRow(JsonWriter& w, const std::vector<std::string>& columns, const std::vector<Cell>& row);
void writeJsonUnits(JsonWriter& w);
// The table's "neutral_zone" object: {COORDINATE: [lo, hi]}, each null where unbounded.
void writeJsonNeutralZone(JsonWriter& w, const ResponseTable& table);
// `warnings`, if any, as a "warnings" list (the key is left out when there are none).
std::string responseJson(const ResponseTable& table, const ModelDescription& model,
                         const std::vector<PlausibilityWarning>& warnings = {});

}  // namespace ankle
