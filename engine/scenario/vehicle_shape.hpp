// Reads a build-up vehicle's [shape] table (docs/vehicle-format.md "How it is drawn"): the Myring
// profile, fins, propeller and colour that `divesim render` and the GUI draw. Every key has a
// default in proportion to the hull, so a file without [shape] still draws a torpedo of its length
// and diameter; the physics never reads it.
#pragma once

#include "model/component_buildup_params.hpp"
#include "model/hull_shape.hpp"
#include "scenario/toml_reader.hpp"

namespace divesim::scenario {

// shape may be absent (all defaults). Length, diameter, propeller diameter and fin chords come from
// the build-up parameters p (one fin is half its pair's area). Errors go to the document's
// diagnostics at the key.
model::HullShape read_hull_shape(TableReader shape, const model::ComponentBuildupParams& p);

}  // namespace divesim::scenario
