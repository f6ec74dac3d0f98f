// lab/lab_tests.hpp -- the laboratory tests on a prepared cylindrical specimen
// (after Cai et al. 2014 §4): uniaxial compression at a constant strain rate with
// unloading, and creep under a servo-held axial stress.
//
// Uniaxial: both platens move towards each other at v = eps_dot H0 / 2 (the specimen
// stays centred) until the axial strain reaches the target, then move back at the
// same speed until the specimen leaves the platens (axial stress <= 0) or the strain
// is back to zero. E and nu come from a least-squares line (GSL) through the loading
// records whose stress is at most sigma_0 + fit_fraction (peak - sigma_0), sigma_0 the
// seating stress at the start: E = d sigma_a / d eps_a,
// nu = d eps_r / d eps_a (eps_a compression positive, eps_r expansion positive).
// Quasi-static check: kinetic energy over the work the
// platens did, E_kin / W, reported as its maximum once W is established (strain
// above 10 % of the target).
//
// Creep: the bottom platen is held; the top platen is a servo (PFC style):
//   v_top = -G (sigma_target(t) - sigma_top),  G = alpha A0 / (k_platen dt),
// k_platen = sum of the normal stiffnesses of the balls touching it. With alpha < 1 the
// platen stress moves a fraction alpha of its error per step as seen through the
// platen's own contacts (the stiffest, immediate response), so the loop is stable for
// alpha < 1 whatever the specimen; |v| is capped at max_speed (default 1 % of H0 per
// ramp_time). The target ramps from the seating stress to sigma over ramp_time (no
// impact), then is held for `duration`; creep time
// starts at the end of the ramp. Reported: strain vs time, and the stress error
// max |sigma_top - sigma| / sigma and its RMS over the hold. Stated error (held by
// tests/lab/lab_test.cpp on a Burger's specimen creeping 70 % over the hold): RMS <= 2 %,
// max <= 10 %, the max at the kink where the ramp ends (measured 1.0-1.1 % and 5.2-6.0 %).
#pragma once
#include "engine/schedule.hpp"
#include "lab/gauges.hpp"

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <vector>

namespace adem {

// One row of a lab test's record.
struct LabRecord {
    double time = 0.0;            // [s] (creep: from the end of the ramp; negative during it)
    double axial_strain = 0.0;    // [-]
    double radial_strain = 0.0;   // [-]
    double stress = 0.0;          // mean of both platens [Pa]
    double stress_top = 0.0;      // [Pa]
    double stress_bottom = 0.0;   // [Pa]
    double target_stress = 0.0;   // creep only [Pa]
    double kinetic = 0.0;         // [J]
    double work = 0.0;            // net work done on the specimen (platens, loads) [J]
    double bonds_intact = 0.0;    // [-]
    double bonds_broken = 0.0;    // [-] (cumulative)
    int phase = 0;                // 0 loading (creep: ramp), 1 unloading (creep: hold)
};

struct UniaxialSpec {
    double strain_rate = 0.0;       // eps_dot > 0, compression [1/s]
    double target_strain = 0.0;     // eps_a at which loading turns to unloading [-]
    bool unload = true;
    int record_every = 10;          // steps between records
    double fit_fraction = 0.4;      // E, nu fitted where sigma_a <= this x peak [-]
    std::int64_t max_steps = 100'000'000;
};

struct UniaxialResult {
    std::vector<LabRecord> records;
    double youngs_modulus = 0.0;        // [Pa]
    double poisson_ratio = 0.0;         // slope of eps_r on eps_a in the fit window [-]
    double poisson_ratio_initial = 0.0; // the same slope over the first 10 % of the peak (theory.md §11.3) [-]
    double poisson_ratio_secant = 0.0;  // eps_r / eps_a at the peak, from the start of the test [-]
    double fit_points = 0.0;            // records in the fit [-]
    double peak_stress = 0.0;           // [Pa]
    double strain_at_peak = 0.0;        // [-]
    double max_kinetic_to_work = 0.0;   // [-]
    double platen_imbalance = 0.0;      // max |sigma_top - sigma_bottom| / peak over the loading [-]
    std::size_t broken_tension = 0, broken_shear = 0;   // by mode (a bond over both counts in both)
    std::int64_t steps = 0;
    double seconds = 0.0;               // wall time
};

struct CreepSpec {
    double stress = 0.0;             // target axial stress, compression > 0 [Pa]
    double ramp_time = 0.0;          // [s] from 0 to the target
    double duration = 0.0;           // hold [s]
    double gain = 0.5;               // alpha in (0, 1) [-]
    double max_speed = 0.0;          // platen speed cap [m/s]; 0: 0.01 H0 / ramp_time
    int record_every = 10;
    std::int64_t max_steps = 100'000'000;
};

struct CreepResult {
    std::vector<LabRecord> records;
    double max_stress_error = 0.0;   // over the hold, relative to the target [-]
    double rms_stress_error = 0.0;   // [-]
    double strain_at_hold_start = 0.0, strain_at_end = 0.0;   // [-]
    std::size_t broken_tension = 0, broken_shear = 0;
    std::int64_t steps = 0;
    double seconds = 0.0;
};

// Both run on a World whose balls sit between two platens (specimen_gauges()); it is
// prepared here if it is not yet. Progress lines go to `progress` when given.
// `at_turn`, when given, sees the World at the turn from loading to unloading;
// `after_step`, when given, sees it after every step (snapshots, drivers/lab_run.hpp).
using WorldObserver = std::function<void(const World&)>;
UniaxialResult run_uniaxial(World& w, const UniaxialSpec& spec, std::ostream* progress = nullptr,
                            const WorldObserver& at_turn = {}, const WorldObserver& after_step = {});
CreepResult run_creep(World& w, const CreepSpec& spec, std::ostream* progress = nullptr,
                      const WorldObserver& after_step = {});

// The servo of the creep test and the seating: the speed [m/s] (positive towards the balls)
// that moves wall k's stress a fraction `gain` of `error` = target - stress [Pa] in one step,
// as seen through its contacts' stiffness, G error with G = gain area / (k_platen dt),
// capped at +-max_speed (max_speed when nothing touches).
double servo_speed(const World& w, int k, double error, double area, double gain, double max_speed);

// A servo wall of a scene (io/scene.hpp [[servo]]): a plane wall moved along its normal by
// servo_speed() to hold the stress the balls put on it at `stress`.
struct WallServo {
    int wall = -1;
    double stress = 0.0;      // target, compression positive [Pa]
    double ramp_time = 0.0;   // a [[schedule]] change of target is reached linearly over this [s]
    double ramp_from = 0.0;   // target before that change [Pa]
    double ramp_start = 0.0;  // its scheduled time [s]
    double area = 0.0;        // the stress is the normal force over it [m^2]
    double gain = 0.5;        // alpha in (0, 1) [-]
    double max_speed = 0.0;   // [m/s]
    bool active = true;       // off once a [[schedule]] entry prescribes the wall's velocity
};
// The balls' normal push on the servo's wall over its area, compression positive [Pa].
double wall_stress(const World& w, const WallServo& s);
// The target at the end of the step from time t [Pa] (the ramp as the creep test's).
double servo_target(const WallServo& s, double t, double dt);
// Sets the wall's velocity for the coming step (an inactive servo leaves it alone).
void drive_servo(World& w, const WallServo& s);
// What a [[schedule]] change does to the servo of its wall: stress sets the target (reached
// over ramp_time from the change's scheduled time, so a restarted run replays it exactly) and
// switches it on, velocity switches it off (the wall then moves as prescribed).
void retarget(std::vector<WallServo>& servos, const ScheduledChange& c, double dt);

// Least-squares line y = c0 + c1 x (GSL); returns c1.
double fitted_slope(const std::vector<double>& x, const std::vector<double>& y);

// E and nu of a constant-rate test's loading records (phase 0), theory.md §11.3: the slopes of
// sigma and eps_r on eps_a over the records up to the strain at the peak with sigma <= sigma_0 +
// fraction (peak - sigma_0), sigma_0 the first record's stress (zeros when fewer than two
// records qualify); and the secant nu (eps_r / eps_a at the peak, counted from the first record).
struct LoadingFit {
    double youngs_modulus = 0.0;   // [Pa]
    double poisson_ratio = 0.0;    // [-]
    std::size_t points = 0;        // records in the window
};
LoadingFit loading_fit(const std::vector<LabRecord>& records, double fraction);
double poisson_secant(const std::vector<LabRecord>& records);

}  // namespace adem
