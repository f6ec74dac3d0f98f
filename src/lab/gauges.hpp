// lab/gauges.hpp -- what the laboratory measures on a cylindrical specimen between two
// platens, measured the same way on the numerical one.
//
// Axis z. Bottom platen: plane wall with normal +z; top platen: normal -z.
//   axial strain    eps_a = (H0 - H) / H0, H the platen gap (compression positive)
//   axial stress    sigma_a = (F_top,z - F_bottom,z) / (2 A0), the mean of the two platen
//                   forces over the initial area A0 = pi R0^2 (compression positive)
//   radial strain   eps_r = sum (r - r0) r0 / sum r0^2 over the lateral shell (balls whose
//                   initial radial distance r0 >= R0 - d_max, held by a bond or a touching
//                   contact at the start) still held now: the least-squares fit of
//                   r = (1 + eps_r) r0, i.e. a lateral gauge (expansion positive). A ball
//                   broken free flies off undamped and leaves the gauge; small bonded
//                   fragments that spall stay in it (after the default specimen's 12 bond
//                   breaks they take the gauge to 1.5 times the axial strain at the peak,
//                   while the median shell ball has moved 0.54 times as far): read the
//                   radial strain after breakage with that in mind.
// R0 = the largest r0 + its ball's radius; d_max the largest ball diameter.
#pragma once
#include "world/world.hpp"

#include <vector>

namespace adem {

struct SpecimenGauges {
    int bottom = -1, top = -1;     // platen wall indices
    double height0 = 0.0;          // H0 [m]
    double radius0 = 0.0;          // R0 [m]
    double area0 = 0.0;            // A0 [m^2]
    Vec3 axis_point = Vec3::Zero();   // a point on the specimen axis (x, y of the centroid)
    std::vector<BallId> shell;     // the lateral shell balls
    std::vector<double> shell_r0;  // their initial radial distances [m]
};

// Finds the platens (plane walls with normals +z and -z) and records the initial geometry.
// Throws std::invalid_argument when there are no such platens or no balls.
SpecimenGauges specimen_gauges(const World& w);

double axial_strain(const World& w, const SpecimenGauges& g);         // [-]
double axial_stress(const World& w, const SpecimenGauges& g);         // [Pa]
double platen_stress(const World& w, const SpecimenGauges& g, int wall);   // one platen's [Pa]
double radial_strain(const World& w, const SpecimenGauges& g);        // [-]

// Balls held by a bond or a touching contact now (1), else 0; indexed by ball id.
std::vector<char> held_balls(const World& w);

// Sum of the normal springs k_n of the balls touching wall k now [N/m] (the stiffness a
// servo-controlled platen sees first, lab/lab_tests.hpp).
double platen_stiffness(const World& w, int k);

// The index of the wall named `name`, or -1.
int wall_named(const World& w, const std::string& name);

}  // namespace adem
