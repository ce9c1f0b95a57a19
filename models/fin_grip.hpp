// The fins' grip on the bed in the layered model: how much of the chains' ratchet conveying the
// fins pass on to the bed, by their height counted in grains. A valley a few grains deep holds
// few locked grains, and the bed above slips over them, while a deeper one carries the bed; the
// DEM's v_c grows with h_F at fixed angles (0.93 to 5.24 mm/s from 0.3 to 0.5 mm at the
// paper's drive), which the chains, built on the fin angles alone, cannot give. The grip
// scales the chains' period means (and their period spread) by (h_F / (4 d))^exponent: the
// paper's fins, 0.4 mm of 0.1 mm grains, are four grains tall, so there the grip is 1 for any
// exponent and a calibration's chain values keep their meaning. The film and the throw then
// act on the scaled means.
#pragma once

#include "core/scenario.hpp"

namespace vibcon {

// (h_F / (4 d))^exponent; 1 at exponent 0 or on a smooth floor. A point-mass bed (d = 0) with
// an exponent other than 0 is an InputError: the grip counts the fins in grains.
double fin_grip(const Scenario& s, double exponent);

}  // namespace vibcon
