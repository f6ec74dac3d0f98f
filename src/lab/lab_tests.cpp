// lab/lab_tests.cpp -- uniaxial constant strain-rate test and servo creep test
// (see lab_tests.hpp).
#include "lab/lab_tests.hpp"

#include "core/progress.hpp"
#include "engine/step.hpp"

#include <gsl/gsl_fit.h>

#include <chrono>
#include <cmath>
#include <ostream>
#include <sstream>
#include <stdexcept>

namespace adem {

namespace {

using clock_type = std::chrono::steady_clock;

std::size_t broken_count(const World& w) { return w.breakages.size(); }

LabRecord record_of(const World& w, const SpecimenGauges& g, int phase)
{
    LabRecord r;
    r.time = w.time;
    r.axial_strain = axial_strain(w, g);
    r.radial_strain = radial_strain(w, g);
    r.stress_top = platen_stress(w, g, g.top);
    r.stress_bottom = platen_stress(w, g, g.bottom);
    r.stress = 0.5 * (r.stress_top + r.stress_bottom);
    r.kinetic = energies(w).kinetic;
    r.work = w.energy.work_in;
    r.bonds_intact = static_cast<double>(w.bond_count());
    r.bonds_broken = static_cast<double>(broken_count(w));
    r.phase = phase;
    return r;
}

std::string strain_text(double strain)
{
    std::ostringstream s;
    s.precision(3);
    s << "strain " << strain;
    return s.str();
}

void count_modes(const World& w, std::size_t& tension, std::size_t& shear)
{
    tension = shear = 0;
    for (const Breakage& b : w.breakages) {   // a bond over both strengths counts in both
        tension += b.mode == BreakMode::tension || b.mode == BreakMode::both;
        shear += b.mode == BreakMode::shear || b.mode == BreakMode::both;
    }
}

}  // namespace

double servo_speed(const World& w, int k, double error, double area, double gain, double max_speed)
{
    const double k_platen = platen_stiffness(w, k);   // theory.md §1.1 springs of the wall pairs
    const double speed = k_platen > 0.0 ? gain * area * error / (k_platen * w.settings.dt) : max_speed;
    return std::clamp(speed, -max_speed, max_speed);
}

double wall_stress(const World& w, const WallServo& s)
{
    return -w.walls[s.wall].force.dot(w.walls[s.wall].direction) / s.area;
}

double servo_target(const WallServo& s, double t, double dt)
{
    if (s.ramp_time <= 0.0) return s.stress;
    const double ramp = std::clamp((t + dt - s.ramp_start) / s.ramp_time, 0.0, 1.0);
    return s.ramp_from + (s.stress - s.ramp_from) * ramp;
}

void drive_servo(World& w, const WallServo& s)
{
    if (!s.active) return;
    const double error = servo_target(s, w.time, w.settings.dt) - wall_stress(w, s);
    const double speed = servo_speed(w, s.wall, error, s.area, s.gain, s.max_speed);
    w.walls[s.wall].velocity = speed * w.walls[s.wall].direction;
}

void retarget(std::vector<WallServo>& servos, const ScheduledChange& c, double dt)
{
    for (WallServo& s : servos) {
        if (s.wall != c.wall) continue;
        if (c.stress) {
            s.ramp_from = s.active ? servo_target(s, c.time, dt) : s.stress;
            s.ramp_start = c.time;
            s.stress = *c.stress;
            s.active = true;
        }
        if (c.velocity) s.active = false;
    }
}

double fitted_slope(const std::vector<double>& x, const std::vector<double>& y)
{
    if (x.size() < 2 || x.size() != y.size()) throw std::invalid_argument("fitted_slope: need two or more points");
    double c0, c1, cov00, cov01, cov11, sumsq;
    gsl_fit_linear(x.data(), 1, y.data(), 1, x.size(), &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
    return c1;
}

UniaxialResult run_uniaxial(World& w, const UniaxialSpec& spec, std::ostream* progress, const WorldObserver& at_turn,
                            const WorldObserver& after_step)
{
    if (!(spec.strain_rate > 0.0) || !(spec.target_strain > 0.0) || spec.record_every < 1)
        throw std::invalid_argument("run_uniaxial: strain_rate and target_strain must be > 0, record_every >= 1");
    if (!w.prepared) prepare(w);
    const SpecimenGauges g = specimen_gauges(w);
    const auto start = clock_type::now();
    const double v = 0.5 * spec.strain_rate * g.height0;   // each platen [m/s]
    w.walls[g.bottom].velocity = Vec3(0.0, 0.0, v);
    w.walls[g.top].velocity = Vec3(0.0, 0.0, -v);
    UniaxialResult out;
    out.records.push_back(record_of(w, g, 0));
    int phase = 0;
    ProgressLine line(progress, "uniaxial");
    const double t_total = (spec.unload ? 2.0 : 1.0) * spec.target_strain / spec.strain_rate;
    for (std::int64_t k = 1; k <= spec.max_steps; ++k) {
        advance(w);
        if (after_step) after_step(w);
        const double eps = axial_strain(w, g);
        const bool record = k % spec.record_every == 0;
        if (phase == 0 && eps >= spec.target_strain) {
            out.records.push_back(record_of(w, g, phase));
            if (at_turn) at_turn(w);
            if (!spec.unload) break;
            phase = 1;   // reverse at this step boundary: the motion over the next step
            w.walls[g.bottom].velocity = Vec3(0.0, 0.0, -v);
            w.walls[g.top].velocity = Vec3(0.0, 0.0, v);
            continue;
        }
        if (phase == 1 && (eps <= 0.0 || axial_stress(w, g) <= 0.0)) {
            out.records.push_back(record_of(w, g, phase));
            break;
        }
        if (record) out.records.push_back(record_of(w, g, phase));
        line.update(w.step, 0, w.time, w.time / t_total, strain_text(eps));
        if (k == spec.max_steps) throw std::runtime_error("run_uniaxial: max_steps reached before the test ended");
    }
    for (Wall& wall : w.walls) wall.velocity = Vec3::Zero();
    out.steps = w.step;
    out.seconds = std::chrono::duration<double>(clock_type::now() - start).count();

    // Peak, fit window, quasi-static ratio, platen balance (loading records).
    for (const LabRecord& r : out.records)
        if (r.phase == 0 && r.stress > out.peak_stress) {
            out.peak_stress = r.stress;
            out.strain_at_peak = r.axial_strain;
        }
    for (const LabRecord& r : out.records) {
        if (r.phase != 0) continue;
        if (r.axial_strain > 0.1 * spec.target_strain && r.work > 0.0)
            out.max_kinetic_to_work = std::max(out.max_kinetic_to_work, r.kinetic / r.work);
        if (out.peak_stress > 0.0)
            out.platen_imbalance = std::max(out.platen_imbalance, std::abs(r.stress_top - r.stress_bottom) / out.peak_stress);
    }
    // The specimen starts at the seating stress sigma_0 the platens held after preparation:
    // the window is sigma_0 + fit_fraction (peak - sigma_0).
    const LoadingFit fit = loading_fit(out.records, spec.fit_fraction);
    out.fit_points = static_cast<double>(fit.points);
    out.youngs_modulus = fit.youngs_modulus;
    out.poisson_ratio = fit.poisson_ratio;   // compression-positive eps_a, expansion-positive eps_r
    out.poisson_ratio_initial = loading_fit(out.records, 0.1).poisson_ratio;
    out.poisson_ratio_secant = poisson_secant(out.records);
    count_modes(w, out.broken_tension, out.broken_shear);
    return out;
}

namespace {

// The loading record at the peak stress (the first of equal ones), or nullptr.
const LabRecord* peak_record(const std::vector<LabRecord>& records)
{
    const LabRecord* peak = nullptr;
    for (const LabRecord& r : records)
        if (r.phase == 0 && (!peak || r.stress > peak->stress)) peak = &r;
    return peak;
}

}  // namespace

LoadingFit loading_fit(const std::vector<LabRecord>& records, double fraction)
{
    LoadingFit out;
    const LabRecord* peak = peak_record(records);
    if (!peak) return out;
    const double sigma_0 = records.front().stress;
    std::vector<double> ea, sa, er;
    for (const LabRecord& r : records)
        if (r.phase == 0 && r.stress <= sigma_0 + fraction * (peak->stress - sigma_0)
            && r.axial_strain <= peak->axial_strain) {
            ea.push_back(r.axial_strain);
            sa.push_back(r.stress);
            er.push_back(r.radial_strain);
        }
    out.points = ea.size();
    if (ea.size() >= 2) {
        out.youngs_modulus = fitted_slope(ea, sa);
        out.poisson_ratio = fitted_slope(ea, er);
    }
    return out;
}

double poisson_secant(const std::vector<LabRecord>& records)
{
    const LabRecord* peak = peak_record(records);
    if (!peak) return 0.0;
    const double d_axial = peak->axial_strain - records.front().axial_strain;
    return d_axial != 0.0 ? (peak->radial_strain - records.front().radial_strain) / d_axial : 0.0;
}

CreepResult run_creep(World& w, const CreepSpec& spec, std::ostream* progress, const WorldObserver& after_step)
{
    if (!(spec.stress > 0.0) || !(spec.ramp_time > 0.0) || !(spec.duration > 0.0) || !(spec.gain > 0.0 && spec.gain < 1.0))
        throw std::invalid_argument("run_creep: stress, ramp_time, duration must be > 0 and gain in (0, 1)");
    if (!w.prepared) prepare(w);
    const SpecimenGauges g = specimen_gauges(w);
    const auto start = clock_type::now();
    const double max_speed = spec.max_speed > 0.0 ? spec.max_speed : 0.01 * g.height0 / spec.ramp_time;
    const double sigma_0 = platen_stress(w, g, g.top);   // seating stress left by the preparation
    const double t0 = w.time + spec.ramp_time;   // hold starts [s]
    const double t_end = t0 + spec.duration;
    w.walls[g.bottom].velocity = Vec3::Zero();
    CreepResult out;
    auto rec = [&](int phase, double target) {
        LabRecord r = record_of(w, g, phase);
        r.time = w.time - t0;
        r.target_stress = target;
        out.records.push_back(r);
    };
    rec(0, 0.0);
    ProgressLine line(progress, "creep");
    double err2 = 0.0;
    std::size_t hold_steps = 0;
    for (std::int64_t k = 1; k <= spec.max_steps && w.time < t_end - 0.5 * w.settings.dt; ++k) {
        const double ramp = std::min(1.0, (w.time + w.settings.dt - (t0 - spec.ramp_time)) / spec.ramp_time);
        const double target = sigma_0 + (spec.stress - sigma_0) * ramp;
        const double error = target - platen_stress(w, g, g.top);
        const double speed = servo_speed(w, g.top, error, g.area0, spec.gain, max_speed);
        w.walls[g.top].velocity = Vec3(0.0, 0.0, -speed);   // positive speed compresses
        advance(w);
        if (after_step) after_step(w);
        const int phase = w.time >= t0 - 0.5 * w.settings.dt ? 1 : 0;
        if (phase == 1) {
            const double e = (platen_stress(w, g, g.top) - spec.stress) / spec.stress;
            out.max_stress_error = std::max(out.max_stress_error, std::abs(e));
            err2 += e * e;
            ++hold_steps;
            if (out.strain_at_hold_start == 0.0) out.strain_at_hold_start = axial_strain(w, g);
        }
        if (k % spec.record_every == 0) rec(phase, target);
        line.update(w.step, 0, w.time, (w.time - (t0 - spec.ramp_time)) / (t_end - (t0 - spec.ramp_time)),
                    strain_text(axial_strain(w, g)));
    }
    if (w.time < t_end - 0.5 * w.settings.dt) throw std::runtime_error("run_creep: max_steps reached before the test ended");
    rec(1, spec.stress);
    for (Wall& wall : w.walls) wall.velocity = Vec3::Zero();
    out.rms_stress_error = hold_steps ? std::sqrt(err2 / static_cast<double>(hold_steps)) : 0.0;
    out.strain_at_end = axial_strain(w, g);
    out.steps = w.step;
    out.seconds = std::chrono::duration<double>(clock_type::now() - start).count();
    count_modes(w, out.broken_tension, out.broken_shear);
    return out;
}

}  // namespace adem
