// REMUS 100 (Hydroid / WHOI; 1.6 m, 19 cm, 31.9 kg) for the component build-up model, with the values
// of T. I. Fossen's Marine Systems Simulator (MSS, MIT licence), CRAFT/AUV/models/remus100.m and the
// library routines it calls. Each value names its source file.
#pragma once

#include "model/component_buildup_params.hpp"

namespace divesim::model {

ComponentBuildupParams remus100_params();

// Normal gravity on the WGS-84 ellipsoid at a geodetic latitude [rad] (Somigliana's formula, MSS
// gravity.m) [m/s^2].
double wgs84_gravity(double latitude);

}  // namespace divesim::model
