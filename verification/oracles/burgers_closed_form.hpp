// oracles/burgers_closed_form.hpp -- closed forms of one Burger's channel (theory.md §5)
// and of the homogeneous uniaxial Burger's material (theory.md §9).
//
// A Burger's channel is a Maxwell element (spring K_m, dashpot C_m) in series with a
// Kelvin element (spring K_k parallel to dashpot C_k). Everything here is derived from
// the constants alone: operator coefficients, relaxation rates, creep compliance J(t),
// relaxation modulus G(t), its integral Phi(t), the response to a constant-rate ramp
// and to a ramp reversed at t1, the zero-force time t0 of that unloading, the limit
// models of §5.3 and the complex modulus G*(omega).
//
// This file never includes src/laws: it is the independent judge of the trapezoidal
// update in laws/burgers_channel.hpp, and may disagree with it.
//
// Infinite constants are exact limits, not errors: C_m = inf locks the Maxwell dashpot
// (standard linear solid), C_k = inf or K_k = inf locks the Kelvin element (Maxwell),
// K_m = inf removes the instantaneous spring, and C_k = 0 turns the Kelvin element into
// a spring. C_m = 0 and K_k = 0 are rejected (no Burger's limit of §5.3).
#pragma once

namespace adem::oracle {

// Constants of one channel. Force channels: N/m and N s/m; moment channels: N m/rad
// and N m s/rad. The closed forms do not care which.
struct BurgersConstants {
    double k_maxwell = 0.0;   // K_m, Maxwell spring     (0, inf]
    double c_maxwell = 0.0;   // C_m, Maxwell dashpot    (0, inf]
    double k_kelvin = 0.0;    // K_k, Kelvin spring      (0, inf]
    double c_kelvin = 0.0;    // C_k, Kelvin dashpot     [0, inf]
};

// Uniaxial Burger's material of theory.md §9 (compression positive): the same
// mathematics with (K_m, C_m, K_k, C_k, F, u) -> (E1, eta1, E2, eta2, sigma, epsilon).
struct BurgersMaterial {
    double e1 = 0.0;     // E1, Maxwell modulus        [Pa]
    double eta1 = 0.0;   // eta1, Maxwell viscosity    [Pa s]
    double e2 = 0.0;     // E2, Kelvin modulus         [Pa]
    double eta2 = 0.0;   // eta2, Kelvin viscosity     [Pa s]
};

BurgersConstants as_constants(const BurgersMaterial& m);

// Throws std::invalid_argument naming the first constant outside its range above.
void validate(const BurgersConstants& c);

// F + p1 F' + p2 F'' = q1 u' + q2 u''  (theory.md §5.1).
struct OperatorCoefficients {
    double p1 = 0.0;   // [s]
    double p2 = 0.0;   // [s^2]
    double q1 = 0.0;   // [N s/m]
    double q2 = 0.0;   // [N s^2/m]
};
OperatorCoefficients operator_coefficients(const BurgersConstants& c);

// Roots r1 < r2 of p2 r^2 - p1 r + 1 = 0 [1/s], computed without cancellation
// (theory.md §5.1). r1 = 0 when C_m = inf; r2 = inf when p2 = 0 (K_m = inf or C_k = 0).
struct BurgersRates {
    double r1 = 0.0;
    double r2 = 0.0;
};
BurgersRates rates(const BurgersConstants& c);

// Two-term exponential (Prony) form of the relaxation modulus,
//   G(t) = a1 exp(-r1 t) + a2 exp(-r2 t),
//   Phi(t) = int_0^t G = w1 (1 - exp(-r1 t)) + w2 (1 - exp(-r2 t)),   w_i = a_i / r_i,
// with the conventions r = 0: the term is a spring (Phi term a t, w = inf) and
// r = inf: the term is instantaneous (G term 0 for t > 0; w may be finite, a dashpot
// seen through an infinitely stiff spring, as for K_m = inf).
struct RelaxationSpectrum {
    double a1 = 0.0, r1 = 0.0, w1 = 0.0;   // slow term [N/m], [1/s], [N s/m]
    double a2 = 0.0, r2 = 0.0, w2 = 0.0;   // fast term
};
RelaxationSpectrum relaxation_spectrum(const BurgersConstants& c);
double relaxation_modulus(const RelaxationSpectrum& s, double t);    // G(t), t >= 0
double relaxation_integral(const RelaxationSpectrum& s, double t);   // Phi(t), t >= 0

// Creep compliance J(t) [m/N]: u = F0 J(t) under F = F0 from t = 0 (C5.1). J(0) = 1/K_m.
double creep_compliance(const BurgersConstants& c, double t);
// Relaxation modulus G(t) [N/m]: F = u0 G(t) after a step u0 at t = 0 (C5.2). G(0) = K_m.
double relaxation_modulus(const BurgersConstants& c, double t);
// Phi(t) = int_0^t G(s) ds [N s/m]; Phi(inf) = C_m.
double relaxation_integral(const BurgersConstants& c, double t);
// Force under u = v t from rest: v Phi(t) (C5.3).
double ramp_force(const BurgersConstants& c, double v, double t);
// Force under u = v t up to t1, then u = v t1 - v (t - t1): v [Phi(t) - 2 Phi(t - t1)].
double ramp_unload_force(const BurgersConstants& c, double v, double t1, double t);
// The time t0 in (t1, 2 t1] at which the unloading force vanishes (GSL Brent bracketing;
// relative tolerance 1e-14 in t). Returns 2 t1 when Phi is linear (elastic limit).
double zero_force_time(const BurgersConstants& c, double t1);

// Limit models of theory.md §5.3, written from their own mechanics (not from the
// Burger's formulas), so that a Burger's channel with extreme constants can be checked
// against them. Spring k [N/m], dashpot c [N s/m].
// Standard linear solid: spring k_m in series with (k_k parallel c_k)  (C_m = inf).
RelaxationSpectrum sls_spectrum(double k_m, double k_k, double c_k);
double sls_creep_compliance(double k_m, double k_k, double c_k, double t);
// Maxwell: spring k in series with dashpot c  (K_k or C_k = inf; C_k -> 0 with k = K_m K_k/(K_m + K_k)).
RelaxationSpectrum maxwell_spectrum(double k, double c);
double maxwell_creep_compliance(double k, double c, double t);
// Linear spring k  (C_m = inf with C_k = inf, or with C_k -> 0 and k = K_m K_k/(K_m + K_k)).
RelaxationSpectrum elastic_spectrum(double k);
double elastic_creep_compliance(double k, double t);

// Complex modulus G*(omega) = G' + i G'' under u = u0 exp(i omega t) [N/m]; phase delta
// in [0, pi/2] with tan(delta) = G''/G'. From the series compliance
// J* = 1/K_m + 1/(i omega C_m) + 1/(K_k + i omega C_k). Low frequency: G* -> i omega C_m
// (viscous); high frequency: G* -> K_m.
struct ComplexModulus {
    double storage = 0.0;     // G'      [N/m]
    double loss = 0.0;        // G''     [N/m]
    double magnitude = 0.0;   // |G*|    [N/m]
    double phase = 0.0;       // delta   [rad]
};
ComplexModulus complex_modulus(const BurgersConstants& c, double omega);

// Continuum wrappers (theory.md §9.2): strain for stress, stress for strain.
inline double creep_compliance(const BurgersMaterial& m, double t) { return creep_compliance(as_constants(m), t); }
inline double relaxation_modulus(const BurgersMaterial& m, double t) { return relaxation_modulus(as_constants(m), t); }
inline double relaxation_integral(const BurgersMaterial& m, double t) { return relaxation_integral(as_constants(m), t); }
// Stress under a constant strain rate eps_dot from rest [Pa].
inline double ramp_stress(const BurgersMaterial& m, double eps_dot, double t) { return ramp_force(as_constants(m), eps_dot, t); }
inline double ramp_unload_stress(const BurgersMaterial& m, double eps_dot, double t1, double t)
{
    return ramp_unload_force(as_constants(m), eps_dot, t1, t);
}
inline double zero_stress_time(const BurgersMaterial& m, double t1) { return zero_force_time(as_constants(m), t1); }
inline ComplexModulus complex_modulus(const BurgersMaterial& m, double omega) { return complex_modulus(as_constants(m), omega); }

}  // namespace adem::oracle
