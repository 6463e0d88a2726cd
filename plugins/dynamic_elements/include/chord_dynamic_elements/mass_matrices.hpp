#pragma once
/// \file mass_matrices.hpp
/// Cubic mass element matrices (thesis 6.3.2, eq. 6.8–6.14), derived again in
/// derivations/cubic_mass.py. Header-only, so unit tests compile it directly.
///
/// Local freedoms (eq. 6.8) in the Updated Lagrangian system of the last equilibrium
/// configuration: 2D (u1, v1, θ1, u2, v2, θ2); 3D (u1, v1, w1, θx1, θy1, θz1, u2, …, θz2).
/// Axial displacement linear, transverse displacements cubic (eq. 6.9) with θz = dv/dx and
/// θy = −dw/dx; the mass m per length lies on the centroidal line, so there is no torsional
/// (or cross-section rotary) inertia. Global M = Tᵀ M_local T (eq. 6.13), which depends only on
/// the chord direction (eq. 6.14): the element behaves alike about local y and z.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <chord_beam/beam_matrices.hpp>
#include <cmath>
#include <stdexcept>

namespace chord::dynamics {

using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Matrix12d = Eigen::Matrix<double, 12, 12>;

/// Cubic-beam transverse block over (v1, θ1, v2, θ2) for total mass M and length L:
/// (M/420)[156 22L 54 −13L; 22L 4L² 13L −3L²; 54 13L 156 −22L; −13L −3L² −22L 4L²];
/// sign = −1 flips the translation–rotation couplings (x–z plane, θy = −dw/dx).
Eigen::Matrix4d cubic_transverse_mass(double M, double L, double sign);

/// 2D local mass (eq. 6.12 restricted to the plane): axial M/3, M/6; transverse cubic.
Matrix6d cubic_mass_local_2d(double M, double L);

/// 3D local mass, eq. 6.12.a (M = mL, eq. 6.12.b); no torsional inertia.
Matrix12d cubic_mass_local_3d(double M, double L);

/// Some right-handed orthonormal triad (rows) whose first row is the unit vector `ex`.
Eigen::Matrix3d triad_with_x(const Eigen::Vector3d& ex);

/// Global cubic mass, eq. 6.13: Tᵀ M_local T with T from the chord direction (dx, dy).
Matrix6d cubic_mass_global_2d(double M, double L, double dx, double dy);

/// Global cubic mass in 3D, eq. 6.13/6.14, for a chord along unit vector `ex` (any y, z).
Matrix12d cubic_mass_global_3d(double M, double L, const Eigen::Vector3d& ex);

/// The rotation matrix of a rotation vector (Rodrigues; exact).
Eigen::Matrix3d rotation_matrix(const Eigen::Vector3d& rotation);

/// The smallest rotation taking unit vector a to unit vector b (a ≠ −b), as a matrix.
Eigen::Matrix3d minimal_rotation(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

/// A triad (rows) moved to a new chord direction `ex`: its y axis is first turned by
/// `rotation` (the mean incremental rotation of the two ends), then made normal to ex (as
/// the element vectors of thesis eq. 2.12), z = x × y.
Eigen::Matrix3d follow_chord(const Eigen::Matrix3d& R, const Eigen::Vector3d& ex,
                             const Eigen::Vector3d& rotation);

}  // namespace chord::dynamics
