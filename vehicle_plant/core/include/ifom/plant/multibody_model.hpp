// The multibody vertical/lateral model of one straddle vehicle (Section 5.1, Fig. 4,
// Eq. 27-28): a car body and two bogies, 12 degrees of freedom. Pure: named state
// indices, a derivative function of (state, inputs), the mass, stiffness and damping
// matrices for the eigen-analysis. Equations: docs/equations.md, "Multibody model".
//
// Degrees of freedom (each body: lateral y, vertical z, roll phi, pitch theta), small
// displacements of each body's centre of gravity from its static equilibrium on
// straight level track, in the track frame at the body (the beam's local frame,
// canted by the superelevation; the car body's frame is the chord between the two
// bogie frames, canted by their mean). y positive to the left (running direction x),
// z up, roll phi positive when the top moves to +y (the sign of Eq. 28), pitch theta
// positive when the front rises. Lateral and roll carry curving (the overturning
// moment, the wheel loads); vertical and pitch carry ride (roughness under every
// running axle, the wheelbase and bogie-spacing filtering). Yaw is left out: the guide
// wheels steer the bogies along the beam, so yaw adds neither to the wheel loads nor
// to the accelerations at the body's centre.
#pragma once

#include "ifom/common/config.hpp"

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <cstdint>

namespace ifom::plant {

enum MultibodyDof : std::size_t {
  kBodyLateral = 0, // y_c [m]
  kBodyVertical,    // z_c [m]
  kBodyRoll,        // phi_c [rad]
  kBodyPitch,       // theta_c [rad]
  kFrontLateral,    // y_1 [m]
  kFrontVertical,   // z_1 [m]
  kFrontRoll,       // phi_1 [rad]
  kFrontPitch,      // theta_1 [rad]
  kRearLateral,     // y_2 [m]
  kRearVertical,    // z_2 [m]
  kRearRoll,        // phi_2 [rad]
  kRearPitch,       // theta_2 [rad]
  kDofCount
};
inline constexpr std::size_t kMultibodyStateSize = 2 * kDofCount; // q, then dq/dt
inline constexpr std::size_t kBogieCount = 2;                     // 0 front, 1 rear
inline constexpr std::size_t kTyreCount = 8; // bogie, axle (front, rear), side (left, right)
inline constexpr std::size_t kBodyCount = 3; // car body, front bogie, rear bogie

using MultibodyState = std::array<double, kMultibodyStateSize>;
using DofMatrix = Eigen::Matrix<double, kDofCount, kDofCount>;
using DofVector = Eigen::Matrix<double, kDofCount, 1>;

// Which contacts (8 running tyres, 8 side-wheel rows) touch: bit i set when contact i
// presses (its force n > 0). Between changes of it the model is linear.
using ContactMode = std::uint32_t;
inline constexpr std::size_t kContactCount = 16;
inline constexpr ContactMode kAllInContact = (ContactMode{1} << kContactCount) - 1;

// Index of running tyre (bogie, axle, side): 4 bogie + 2 axle + side, side 0 left.
constexpr std::size_t tyre_index(std::size_t bogie, std::size_t axle, std::size_t side) {
  return 4 * bogie + 2 * axle + side;
}

// Inputs at one instant (held by the caller; see MultibodyPlant for how they come from
// the longitudinal motion and the line). Body index 0 car body, 1 front, 2 rear bogie.
struct MultibodyInputs {
  // Lateral load per unit mass in the body's track frame, g sin(cant) - v^2 k cos(cant),
  // k the curvature (> 0 to the left), cant signed like k [m/s^2].
  std::array<double, kBodyCount> lateral_mps2{};
  // Vertical specific load minus g: g cos(cant) + v^2 k sin(cant) + v^2 k_v - g, k_v the
  // vertical curvature (d grade / dx, > 0 in a sag) [m/s^2].
  std::array<double, kBodyCount> vertical_excess_mps2{};
  // Cant of each bogie's frame minus the car body's frame's, and its rate [rad, rad/s].
  std::array<double, kBogieCount> twist_rad{};
  std::array<double, kBogieCount> twist_rate_radps{};
  // Running-surface elevation under each tyre and its rate v dz/dx [m, m/s].
  std::array<double, kTyreCount> road_m{};
  std::array<double, kTyreCount> road_rate_mps{};
};

// What the model gives at one state.
struct MultibodyOutputs {
  std::array<double, kTyreCount> tyre_load_N{}; // vertical running-tyre loads, >= 0 [N]
  // Per bogie: the loads of its two axles on the left and right side [N], and Eq. 11,
  // D = (P2 - P1) / (P2 + P1), P2 the larger (load-increase) side, P1 the smaller [-].
  std::array<double, kBogieCount> left_load_N{};
  std::array<double, kBogieCount> right_load_N{};
  std::array<double, kBogieCount> overturning{};
  std::size_t governing_bogie{0};   // the bogie with the larger D
  double overturning_coefficient{}; // max over the bogies [-]
  // Specific force at the car body's centre of gravity along its own axes (a floor
  // accelerometer there): lateral, positive to the left, and vertical minus g [m/s^2].
  double body_lateral_acceleration_mps2{};
  double body_vertical_acceleration_mps2{};
  double body_roll_rad{};                       // relative to its track frame [rad]
  std::array<double, kDofCount> acceleration{}; // d^2 q / dt^2 [m/s^2, rad/s^2]
};

class MultibodyModel {
public:
  // mass_kg: the whole vehicle (empty + load); the car body takes mass_kg - 2 bogies.
  // Throws std::invalid_argument on parameters it cannot run with.
  MultibodyModel(const config::VehicleParams &params, double mass_kg, double gravity_mps2);

  // f(y, inputs): dq/dt = qdot, M d(qdot)/dt = Q(q, qdot, inputs).
  MultibodyState derivative(const MultibodyState &y, const MultibodyInputs &inputs) const;
  MultibodyOutputs evaluate(const MultibodyState &y, const MultibodyInputs &inputs) const;

  // The linear model with every wheel in contact: M q'' + C q' + K q = Q(inputs).
  // K includes the geometric (gravity and preload) stiffness.
  DofMatrix mass_matrix() const;
  DofMatrix stiffness_matrix() const { return stiffness_matrix(kAllInContact); }
  DofMatrix damping_matrix() const { return damping_matrix(kAllInContact); }

  // The model within one contact mode is linear: M q'' + C_m q' + K_m q = g_m(inputs),
  // the lifted contacts' springs and dampers left out of K_m, C_m and their preloads
  // released in g_m (the generalized loads at q = 0, dq/dt = 0 in that mode).
  DofMatrix stiffness_matrix(ContactMode mode) const;
  DofMatrix damping_matrix(ContactMode mode) const;
  DofVector mode_load(ContactMode mode, const MultibodyInputs &inputs) const;
  // The contacts that press at this state (force n > 0).
  ContactMode contact_mode(const MultibodyState &y, const MultibodyInputs &inputs) const;

  // Geometry the plant needs: longitudinal offsets behind the front [m].
  double bogie_offset_m(std::size_t bogie) const; // bogie centre behind the front
  double tyre_offset_m(std::size_t tyre) const;   // axle behind the front
  double body_offset_m() const { return 0.5 * length_m_; }

  double gravity_mps2() const { return gravity_mps2_; }

  // One spring-damper. Its deflection is e = sign (b . q) + input, b a sparse row of at
  // most 5 DOFs; its force n = preload + k e + c de/dt, held >= 0 for a contact (a tyre
  // or wheel that can lift off). Its generalized force is -sign (n - preload) b: the
  // preload is balanced in the static equilibrium (q = 0).
  struct Element {
    std::array<std::size_t, 5> dof{};
    std::array<double, 5> coefficient{};
    std::size_t terms{0};
    double sign{1.0};
    double stiffness{}; // [N/m]
    double damping{};   // [N s/m]
    double preload{};   // [N]
    bool contact{false};
    std::size_t contact_bit{}; // its bit in ContactMode (contacts only)
    int twist_bogie{-1};       // input = twist_coefficient * twist of this bogie, -1 none
    double twist_coefficient{};
    int road_tyre{-1}; // input = road elevation under this tyre, -1 none
    void add(std::size_t index, double value) {
      dof[terms] = index;
      coefficient[terms] = value;
      ++terms;
    }
  };
  // 8 air-spring elements (vertical, lateral), 8 running tyres, 8 side-wheel rows.
  static constexpr std::size_t kElementCount = 24;

private:
  void build_elements();
  DofMatrix assemble(bool damping, ContactMode mode) const;
  void add_body_loads(const MultibodyInputs &inputs, std::array<double, kDofCount> &force) const;
  // n = preload + k e + c de/dt, not held >= 0; y null: the state q = 0, dq/dt = 0.
  double element_force_N(const Element &e, const MultibodyState *y,
                         const MultibodyInputs &inputs) const;
  void accumulate_forces(const MultibodyState &y, const MultibodyInputs &inputs,
                         std::array<double, kDofCount> &force,
                         std::array<double, kTyreCount> *tyre_load_N) const;

  config::MultibodyParams p_;
  double length_m_;
  double half_wheelbase_m_;
  double guide_preload_N_;
  double stabilizing_preload_N_;
  double gravity_mps2_;
  double body_mass_kg_;
  double static_tyre_load_N_;
  std::array<double, kDofCount> mass_{};      // diagonal of M [kg, kg m^2]
  std::array<double, kDofCount> geometric_{}; // diagonal geometric stiffness [N/m, N m/rad]
  std::array<Element, kElementCount> elements_{};
};

} // namespace ifom::plant
