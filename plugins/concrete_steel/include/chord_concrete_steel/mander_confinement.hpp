#pragma once
/// \file mander_confinement.hpp
/// Confined strength and strains of Mander, Priestley & Park (1988). Magnitudes here (all
/// positive): the materials apply chord's sign (compression negative).

namespace chord::concrete_steel {

/// Confined strength for equal effective lateral confining stresses f'l on both axes
/// (circular hoops or spirals, or a square core with equal reinforcement), from the
/// five-parameter William-Warnke surface of Mander et al. (1988), eq. 29:
///   f'cc = f'co (-1.254 + 2.254 sqrt(1 + 7.94 f'l/f'co) - 2 f'l/f'co).
double mander_confined_strength(double fco, double fl);

/// Confined strength for unequal effective lateral stresses f'l1 >= f'l2 (rectangular cores):
/// the triaxial state (-f'l1, -f'l2, -f'cc) on the five-parameter surface of Mander et al.
/// (1988, eq. 30-33: William & Warnke's elliptic interpolation between the meridians fitted by
/// Elwi & Murray to Schickert & Winkler's tests), solved for f'cc. Equal to
/// mander_confined_strength when f'l1 = f'l2.
double mander_confined_strength(double fco, double fl1, double fl2);

/// Effective lateral confining stress of circular hoops or spirals (Mander et al. eq. 19):
/// f'l = ke rho_s fyh / 2, with rho_s the volumetric ratio of the transverse steel.
inline double circular_confining_stress(double rho_s, double fyh, double ke) {
  return 0.5 * ke * rho_s * fyh;
}

/// Strain at the confined strength (Mander et al. eq. 5, after Richart et al.):
/// eps_cc = eps_co (1 + 5 (f'cc/f'co - 1)).
inline double mander_peak_strain(double eps_co, double fco, double fcc) {
  return eps_co * (1.0 + 5.0 * (fcc / fco - 1.0));
}

/// Ultimate (first hoop fracture) strain of Priestley, Seible & Calvi (1996), an energy
/// balance simplified from Mander et al.: eps_cu = 0.004 + 1.4 rho_s fyh eps_su / f'cc.
inline double priestley_ultimate_strain(double rho_s, double fyh, double eps_su, double fcc) {
  return 0.004 + 1.4 * rho_s * fyh * eps_su / fcc;
}

}  // namespace chord::concrete_steel
